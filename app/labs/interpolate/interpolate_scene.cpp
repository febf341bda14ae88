#include "labs/interpolate/interpolate_scene.hpp"

#include <string>

#include "labs/camera_presets.hpp"
#include "scene/draw.hpp"
#include "scene/framing.hpp"
#include "scene/spacecraft.hpp"

namespace gimbal::labs::interpolate {

using namespace gimbal::scene;

namespace {

using Eigen::Vector3f;
using Eigen::Vector4f;

const Vector4f kAxisColor{0.85f, 0.85f, 0.85f, 0.8f};
const Vector4f kEndColor{1.0f, 1.0f, 1.0f, 1.0f};

// The ghosts of the paths not drawn in the livery, one flat colour each, built once.
const std::shared_ptr<const Mesh>& ghostOf(Interpolation method) {
  static const std::array<std::shared_ptr<const Mesh>, 3> ghosts{
      scene::flatSpacecraft(methodColor(Interpolation::EulerLinear)),
      scene::flatSpacecraft(methodColor(Interpolation::Slerp)),
      scene::flatSpacecraft(methodColor(Interpolation::Nlerp))};
  return ghosts[static_cast<std::size_t>(method)];
}

const std::shared_ptr<const Mesh>& sphere() {
  static const std::shared_ptr<const Mesh> mesh =
      std::make_shared<const Mesh>(makeSphere(kTrailRadius, 64, 32, {0.45f, 0.55f, 0.75f}));
  return mesh;
}

Vector3f onSphere(const EulerParams& q, int bodyAxis) {
  return kTrailRadius * q.toActive().col(bodyAxis).cast<float>();
}

// Slerp's and nlerp's trails coincide (the same arc): slerp's is drawn wide and nlerp's thin
// on top, so that both show.
float trailWidth(Interpolation method) {
  switch (method) {
    case Interpolation::EulerLinear:
      return 3.0f;
    case Interpolation::Slerp:
      return 5.0f;
    case Interpolation::Nlerp:
      return 2.0f;
  }
  return 2.0f;
}

// Where a body axis went along `path` up to the time shown, ending at the exact present.
LineBatch trail(const char* point, int bodyAxis, const InterpolateModel& m,
                const PathSeries& path) {
  LineBatch b = batch(trailTag(point, path.method).c_str(), trailWidth(path.method), true);
  b.subject = true;  // the paths are what the lab compares
  const Vector4f color = opaque(methodColor(path.method));
  const std::vector<double>& time = m.run->time();
  Vector3f from = onSphere(path.q.front(), bodyAxis);
  for (std::size_t i = 1; i < time.size() && time[i] < m.state.time; ++i) {
    const Vector3f to = onSphere(path.q[i], bodyAxis);
    segment(b, from, to, color);
    from = to;
  }
  segment(b, from, onSphere(m.at(path.method), bodyAxis), color);
  return b;
}

void addEnd(Scene& scene, const EulerParams& q, const char* name) {
  for (int axis : {0, 1}) {
    const Vector3f p = onSphere(q, axis);
    LineBatch tick = batch("end", 3.0f, true);
    segment(tick, 0.96f * p, 1.06f * p, kEndColor);
    scene.lines.push_back(std::move(tick));
    scene.labels.push_back(
        {1.1f * p, std::string(name) + (axis == 0 ? " nose" : " panel"), kEndColor});
  }
}

}  // namespace

std::string trailTag(const char* point, Interpolation method) {
  return std::string(point) + "-" + std::string(toString(method));
}

Eigen::Vector3f methodColor(Interpolation method) {
  switch (method) {
    case Interpolation::EulerLinear:
      return {1.00f, 0.60f, 0.20f};
    case Interpolation::Slerp:
      return {0.35f, 0.85f, 1.00f};
    case Interpolation::Nlerp:
      return {0.60f, 0.30f, 1.00f};  // darker than slerp's cyan, for red–green deficiencies
  }
  return {1, 1, 1};
}

Camera autoCamera(float aspect) {
  // From the front left, 30° up, so the nose (x) turns toward the lower left; the sphere
  // holds the trails, the slerp axis and its label.
  return scene::frameSphere(Vector3f::Zero(), kTrailRadius + 0.8f, Vector3f(8.8f, 7.8f, 7.2f),
                            aspect);
}

Scene buildScene(const InterpolateModel& m, const Camera& camera) {
  Scene scene;
  scene.camera = camera;
  scene::setSpaceSky(scene.environment);

  // Slerp in the livery when it is shown; otherwise the one path shown.
  const Interpolation solid = shows(m.state.show, Interpolation::Slerp) ? Interpolation::Slerp
                              : m.state.show == InterpolationShow::Euler
                                  ? Interpolation::EulerLinear
                                  : Interpolation::Nlerp;
  float labelLift = 0.0f;
  for (Interpolation method : kInterpolations) {
    if (!shows(m.state.show, method)) continue;
    const EulerParams& q = m.at(method);
    const bool livery = method == solid;
    scene.meshes.push_back({livery ? scene::spacecraftModels().body : ghostOf(method),
                            placement(q.toActive(), Vector3f::Zero()),
                            livery ? scene::foilMaterial() : scene::ghostMaterial(), true});
    // The labels stand one above the other when the bodies are close.
    scene.labels.push_back(
        {q.toActive().cast<float>() * (1.15f * scene::kNoseTip) + Vector3f(0, 0, labelLift),
         methodName(method), opaque(methodColor(method))});
    labelLift -= 0.4f;
    scene.lines.push_back(trail("nose", 0, m, m.run->path(method)));
    scene.lines.push_back(trail("panel", 1, m, m.run->path(method)));
  }
  Material glass;
  glass.specular = 0.0f;
  glass.emissive = 0.6f;
  glass.opacity = 0.08f;
  scene.meshes.push_back({sphere(), Eigen::Matrix4f::Identity(), glass});

  addEnd(scene, m.run->quaternions().a, "A");
  addEnd(scene, fromEuler(m.run->ends().sequence, m.run->ends().to), "B");

  const Turn& turn = m.run->slerpTurn();
  if (shows(m.state.show, Interpolation::Slerp) && turn.angle > 0.0) {
    // The body axis of A⁻¹B, in the world: slerp turns about it at a constant rate, so each
    // body point moves on a circle around it.
    const Vector3f axis = (m.run->quaternions().a.toActive() * turn.axis).cast<float>();
    LineBatch line = batch(kTagSlerpAxis, 2.0f, true);
    segment(line, -(kTrailRadius + 0.6f) * axis, (kTrailRadius + 0.6f) * axis, kAxisColor);
    scene.lines.push_back(std::move(line));
    scene.labels.push_back({(kTrailRadius + 0.8f) * axis, "slerp axis", kAxisColor});
  }
  return scene;
}

}  // namespace gimbal::labs::interpolate
