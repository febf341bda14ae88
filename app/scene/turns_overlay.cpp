#include "scene/turns_overlay.hpp"

#include <cmath>

#include "scene/draw.hpp"
#include "scene/euler_gimbal.hpp"
#include "scene/models.hpp"

namespace gimbal::scene {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector4f;

constexpr const char* kPrimes[3] = {"", "′", "″"};
const Color kTurnColor{1.0f, 0.85f, 0.30f};  // the turn in progress: the lessons' question gold

Vector3f at(const Vector3d& direction, float length) {
  return kGimbalCenter + length * direction.cast<float>();
}

// The frame after k turns as a triad of the axis colours, `alpha` opaque, its axes named
// with k primes (intrinsic) or as the body's after turn k (extrinsic, whose turns are about
// the fixed axes).
void frameTriad(Scene& scene, LineBatch& lines, const SequenceTurns& turns, int k, float length,
                float alpha) {
  static const char* const kLetters[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    const Color c = axisColor(axis) * 0.55f + Color::Constant(0.45f);
    const Vector4f color(c.x(), c.y(), c.z(), alpha);
    const Vector3f tip = at(turns.after[static_cast<std::size_t>(k)].col(axis), length);
    segment(lines, kGimbalCenter, tip, color);
    scene.labels.push_back({tip, std::string(kLetters[axis]) + kPrimes[k], color});
  }
}

}  // namespace

void addTurnsOverlay(Scene& scene, const SequenceTurns& turns, double made, bool locked,
                     bool showLock) {
  const int current = static_cast<int>(std::floor(made));  // the turn in progress or next
  const double fraction = made - current;

  // The world's axes, and each frame an earlier turn left that the body has moved on from:
  // the newer one stronger.
  LineBatch frames = batch(kTagTurnFrames, 2.0f, false);
  frameTriad(scene, frames, turns, 0, 2.2f, 0.5f);
  for (int k = 1; k <= current; ++k) {
    if (k == current && fraction == 0.0) break;  // the body's own triad shows it
    frameTriad(scene, frames, turns, k, 1.9f, k == current ? 0.85f : 0.5f);
  }
  scene.lines.push_back(std::move(frames));

  // The turn in progress (or, between turns, the next): its axis through the gimbal and an
  // arc of what it has turned so far.
  const auto i = static_cast<std::size_t>(current);
  const bool lockTurn = locked && current == 2 && showLock;
  const Vector4f color = opaque(lockTurn ? kLockHighlight : kTurnColor);
  const Vector3d& axis = turns.axis[i];
  LineBatch turn = batch(kTagTurnAxis, 5.0f, false);
  const float reach = kGimbalRingRadius[0] + 0.6f;
  segment(turn, at(-axis, reach), at(axis, reach), color);
  const int across = (turns.sequence.axes[i] + 1) % 3;
  const Vector3d start = turns.after[i].col(across);
  const double turned = fraction * turns.angles[static_cast<int>(i)];
  arc(turn, kGimbalCenter, axis, start, turned, 1.6f, color);
  const std::string name = turns.axisName(current);
  const char* angle = kAngleNames[current];
  const std::string text =
      fraction > 0.0 ? "turn " + std::to_string(current + 1) + " about " + name + ": " + angle +
                           " = " + degreesText(turned) + " of " + degreesText(turns.angles[current])
                     : "next: turn " + std::to_string(current + 1) + " about " + name + " by " +
                           angle + " = " + degreesText(turns.angles[current]);
  scene.labels.push_back({at(axis, reach + 0.3f), text, color});
  scene.lines.push_back(std::move(turn));
  if (current != 2) return;

  // Before turn 3, turn 1's axis as it now stands: at lock turn 3's falls onto it.
  const Color first = lockTurn ? kLockHighlight : Color(kTurnColor * 0.7f);
  LineBatch firstAxis = batch(kTagTurnAxis, 2.0f, false);
  const Vector3d& a1 = turns.firstAxisAtThird;
  segment(firstAxis, at(-a1, reach + 0.4f), at(a1, reach + 0.4f), opaque(first));
  scene.lines.push_back(std::move(firstAxis));
  // Optional: the panel says the same, in full.
  scene.labels.push_back(
      {at(-a1, reach + 0.7f),
       lockTurn ? "turn 3 on turn 1's axis" : "turn 1's axis (" + turns.axisName(0) + ")",
       opaque(first), true});
}

}  // namespace gimbal::scene
