#include "labs/control/control_scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "labs/camera_presets.hpp"
#include "scene/draw.hpp"
#include "scene/framing.hpp"
#include "scene/spacecraft.hpp"

namespace gimbal::labs::control {

using namespace gimbal::scene;

namespace {

using Eigen::Vector3f;
using Eigen::Vector4f;

const Vector4f kRateColor{1.00f, 0.85f, 0.20f, 1.0f};
const Vector4f kTorqueColor{1.00f, 0.35f, 0.45f, 1.0f};
const Vector4f kNoseColor{1.00f, 0.95f, 0.70f, 0.9f};
const Vector4f kPanelColor{0.45f, 1.00f, 0.55f, 0.9f};
const Vector4f kEigenaxisColor{0.80f, 0.60f, 1.00f, 1.0f};
// A path has at most this many segments, however many steps the run has.
constexpr std::size_t kPathSegments = 600;
constexpr float kEigenaxisReach = 3.0f;  // metres each side of the centre

Vector4f withAlpha(const Vector3f& c, float alpha) { return {c.x(), c.y(), c.z(), alpha}; }

Eigen::Matrix3f rotationOf(const EulerParams& q) { return q.toActive().cast<float>(); }

// Where `bodyPoint` went over samples 0..last of `run`.
LineBatch path(const char* tag, const ControlRun& run, std::size_t last, const Vector3f& bodyPoint,
               const Vector4f& color) {
  LineBatch b = batch(tag, 2.5f, true);
  b.subject = true;  // the turn the law makes
  const std::size_t stride = std::max<std::size_t>(1, (last + kPathSegments - 1) / kPathSegments);
  Vector3f from = rotationOf(run.sample(0).state.q) * bodyPoint;
  for (std::size_t i = 0; i < last;) {
    i = std::min(last, i + stride);
    const Vector3f to = rotationOf(run.sample(i).state.q) * bodyPoint;
    segment(b, from, to, color);
    from = to;
  }
  return b;
}

// The ghost's label is at its nose, moved by `labelOffset` (world), so that the labels of
// two ghosts at about the same attitude stand one above the other.
void addGhost(Scene& scene, const std::shared_ptr<const Mesh>& mesh, const EulerParams& q,
              const std::string& label, const Vector3f& labelOffset, const Vector3f& color) {
  scene.meshes.push_back({mesh, placement(q.toActive(), Vector3f::Zero()), scene::ghostMaterial()});
  scene.labels.push_back(
      {rotationOf(q) * (1.15f * scene::kNoseTip) + labelOffset, label, opaque(color)});
}

// An arrow from the centre for a body-frame vector, drawn on top of the spacecraft.
void addArrow(Scene& scene, const char* tag, const Eigen::Matrix3f& R, const Eigen::Vector3d& v,
              float scale, const char* label, const Vector4f& color) {
  const Vector3f tip = scale * (R * v.cast<float>());
  LineBatch b = batch(tag, 3.5f, false);
  arrow(b, Vector3f::Zero(), tip, scene.camera.eye, color);
  scene.lines.push_back(std::move(b));
  if (tip.norm() > 0.05f) scene.labels.push_back({1.08f * tip, label, color});
}

// The error's eigenaxis through the centre, and (unless concealed) the arc the nose would
// sweep turning the angle still to go about it (dashed).
void addEigenaxis(Scene& scene, const Eigen::Matrix3f& R, const RemainingTurn& turn,
                  bool turnConcealed) {
  const Vector3f axis = R * turn.axis.cast<float>();
  LineBatch b = batch(kTagEigenaxis, 2.5f, false);
  segment(b, -kEigenaxisReach * axis, kEigenaxisReach * axis, kEigenaxisColor);
  if (turnConcealed) {
    scene.lines.push_back(std::move(b));
    scene.labels.push_back({(kEigenaxisReach + 0.2f) * axis, "q_e axis", kEigenaxisColor});
    return;
  }
  const Vector3f nose = R * scene::kNoseTip;
  const int steps = std::max(8, static_cast<int>(std::ceil(turn.angle / (2 * kPi) * 96)));
  for (int i = 0; i + 1 < steps; i += 2) {
    const auto at = [&](int j) {
      const float a = static_cast<float>(turn.angle * j / steps);
      return Vector3f(Eigen::AngleAxisf(-a, axis) * nose);
    };
    segment(b, at(i), at(i + 1), kEigenaxisColor);
  }
  scene.lines.push_back(std::move(b));
  scene.labels.push_back({(kEigenaxisReach + 0.2f) * axis,
                          "q_e axis: " + degreesText(turn.angle) + " to go", kEigenaxisColor});
}

}  // namespace

double errorDegrees(const SimulationSample& sample) {
  return rad2deg(sample.qe.toAxisAngle().angle);
}

Camera autoCamera(float aspect) {
  // From the front right, 30° up; the sphere holds the solar panels' paths (the subject,
  // 2.8 m out) and the remaining turn's axis (3 m); the longest arrows may reach past it.
  return scene::frameSphere(Vector3f(0.0f, 0.0f, -0.2f), 3.5f, Vector3f(8.8f, -7.8f, 7.2f), aspect);
}

Scene buildScene(const ControlModel& model, const Camera& camera, bool turnConcealed) {
  Scene scene;
  scene.camera = camera;
  scene::setSpaceSky(scene.environment);

  const scene::SpacecraftModels& lib = scene::spacecraftModels();
  const ControlRun& run = *model.run;
  const SimulationSample& now = model.now();
  const Eigen::Matrix3f R = rotationOf(now.state.q);

  scene.meshes.push_back(
      {lib.body, placement(now.state.q.toActive(), Vector3f::Zero()), scene::foilMaterial(), true});
  scene.labels.push_back({R * (1.15f * scene::kNoseTip), "nose", kNoseColor});
  scene.lines.push_back(path(kTagNosePath, run, model.index, scene::kNoseTip, kNoseColor));
  scene.lines.push_back(path(kTagPanelPath, run, model.index, scene::kPanelTip, kPanelColor));

  if (errorDegrees(now) > kGhostToleranceDeg) {
    addGhost(scene, lib.desiredGhost, run.controller.desired, "desired q_d", Vector3f::Zero(),
             scene::kDesiredGhostColor);
  }
  // Not the same test: at η_e = −1 the plain law still has a whole turn to go.
  const RemainingTurn turn = remainingTurn(run.controller, now.qe);
  if (rad2deg(turn.angle) > kGhostToleranceDeg) addEigenaxis(scene, R, turn, turnConcealed);
  if (const SimulationSample* other = model.otherNow()) {
    const std::string name = std::string(lawName(model.other->law)) + " law";
    addGhost(scene, lib.otherGhost, other->state.q, name, Vector3f(0, 0, -0.45f),
             scene::kOtherGhostColor);
    scene.lines.push_back(path(kTagOtherPath, *model.other, model.index, scene::kNoseTip,
                               withAlpha(scene::kOtherGhostColor, 0.9f)));
  }
  addArrow(scene, kTagRate, R, now.state.omega, kRateScale, "ω", kRateColor);
  addArrow(scene, kTagTorque, R, now.torque, kTorqueScale, "u", kTorqueColor);
  return scene;
}

}  // namespace gimbal::labs::control
