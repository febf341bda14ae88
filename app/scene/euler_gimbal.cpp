#include "scene/euler_gimbal.hpp"

#include <string>

#include "scene/draw.hpp"
#include "scene/framing.hpp"
#include "scene/models.hpp"
#include "text/number_text.hpp"

namespace gimbal::scene {

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector4f;

// A rotation taking +z to the unit axis `axis` (0/1/2), so that +z primitives (pins, tori)
// can be laid along or around a coordinate axis.
Eigen::Matrix3d zTo(int axis) {
  switch (axis) {
    case 0:
      return axisRotation(1, kPi / 2);
    case 1:
      return axisRotation(0, -kPi / 2);
    default:
      return Eigen::Matrix3d::Identity();
  }
}

}  // namespace

Camera eulerGimbalCamera(float aspect) {
  // A 3/4 view from the front left, 25° up, from azimuth 70°: the plane the outer and
  // middle rings fold into at lock faces the camera for both lock presets (α = 40° in
  // ZYX, and ZXZ). The sphere holds the rings, the axles and their labels.
  return frameSphere(kGimbalCenter, 3.9f, Vector3f(4.04f, 11.05f, 5.48f), aspect);
}

RingPlacement ringPlacement(const GimbalModel& model, int ring) {
  const EulerSequence& nested = model.nested;
  const auto n = static_cast<std::size_t>(ring);
  // Ring frames: the outer turns by the first angle, the middle by the second inside it,
  // the inner (carrying the aircraft) is the whole attitude R.
  const Eigen::Matrix3d frame =
      ring == 0   ? axisRotation(nested.axes[0], model.nestedAngles[0])
      : ring == 1 ? Eigen::Matrix3d(axisRotation(nested.axes[0], model.nestedAngles[0]) *
                                    axisRotation(nested.axes[1], model.nestedAngles[1]))
                  : model.R;
  // The outer and middle rings' planes hold their own axle and the next ring's, so at
  // lock (a3 ∥ a1) those two fold into one plane, as in a real gimbal. The inner ring
  // stands across the middle ring's axle, to be seen apart from it.
  const int normal = ring < 2 ? 3 - nested.axes[n] - nested.axes[n + 1] : nested.axes[1];
  return {frame, frame * zTo(normal), kGimbalRingRadius[n], model.axes.axes.col(ring)};
}

Scene eulerGimbalScene(const GimbalModel& model, const Camera& camera, bool showDetermined,
                       int highlighted) {
  Scene scene;
  scene.camera = camera;
  const Models& lib = models();
  const Vector3d& written = model.angles;
  const EulerSequence& nested = model.nested;
  const Eigen::Matrix3d& R = model.R;
  const bool locked = model.locked();

  Material lacquer;
  lacquer.specular = 0.6f;
  lacquer.shininess = 40.0f;
  for (int n = 0; n < 3; ++n) {
    const auto ring = static_cast<std::size_t>(n);
    const int axis = nested.axes[ring];
    const RingPlacement place = ringPlacement(model, n);
    const bool aligned = locked && n != 1;  // at lock a1 and a3 coincide
    Material finish = lacquer;
    if (n == highlighted) finish.emissive = 0.35f;  // lit: under the pointer or in the hand
    scene.meshes.push_back({lib.gimbalRings[ring][static_cast<std::size_t>(axis)],
                            placement(place.orientation, kGimbalCenter), finish, true});
    scene.meshes.push_back({lib.gimbalPins[ring][aligned ? 3 : static_cast<std::size_t>(axis)],
                            placement(place.frame * zTo(axis), kGimbalCenter), lacquer});

    const Vector3f a = model.axes.axes.col(n).cast<float>();
    const float reach = kGimbalRingRadius[ring] + (n == 0 ? 0.9f : 0.35f);
    const Vector4f color = aligned ? opaque(kLockHighlight) : opaque(ringColor(n, axis));
    LineBatch axle = batch(kTagAxle, aligned ? 5.0f : 3.0f, false);
    segment(axle, kGimbalCenter - reach * a, kGimbalCenter + reach * a, color);
    scene.lines.push_back(std::move(axle));
    const int w = model.writtenIndex[ring];
    static const char* const kRingNames[3] = {"outer", "middle", "inner"};
    scene.labels.push_back({kGimbalCenter + (reach + 0.25f) * a,
                            std::string(kRingNames[n]) + " a" + std::to_string(n + 1) + " " +
                                kAxisNames[axis] + " " + kAngleNames[w] + " = " +
                                degreesText(written[w], w == 1 ? middleDecimals(model) : 1),
                            color});
  }

  Material paint;
  paint.specular = 0.15f;
  paint.shininess = 16.0f;
  scene.meshes.push_back({lib.gimbalAircraft, placement(R, kGimbalCenter), paint});
  LineBatch triad = batch(kTagBodyTriad, 2.5f, false);
  static const char* const kBodyNames[3] = {"x body", "y body", "z body"};
  for (int k = 0; k < 3; ++k) {
    const Color c = axisColor(k) * 0.55f + Color::Constant(0.45f);
    const Vector3f tip = kGimbalCenter + 1.5f * R.col(k).cast<float>();
    segment(triad, kGimbalCenter, tip, opaque(c));
    scene.labels.push_back({tip, kBodyNames[k], opaque(c)});
  }
  scene.lines.push_back(std::move(triad));

  if (locked) {
    const char* combination = combinationSymbol(model.solution.combination);
    const Vector3f below = kGimbalCenter - Vector3f(0, 0, kGimbalRingRadius[0] + 1.2f);
    scene.labels.push_back({below, "gimbal lock: axles a1 ‖ a3", opaque(kLockHighlight)});
    if (showDetermined) {
      scene.labels.push_back({below - Vector3f(0, 0, 0.45f),
                              std::string("only ") + combination + " is determined = " +
                                  degreesText(model.solution.combinationValue),
                              opaque(kLockHighlight)});
    }
  }
  return scene;
}

int middleDecimals(const GimbalModel& model) {
  return model.nearLock() ? decimalsApart(model.lockDistanceDeg, 3) : 1;
}

}  // namespace gimbal::scene
