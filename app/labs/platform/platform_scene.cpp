#include "labs/platform/platform_scene.hpp"

#include <string>

#include "labs/camera_presets.hpp"
#include "scene/draw.hpp"
#include "scene/framing.hpp"
#include "scene/models.hpp"
#include "scene/spacecraft.hpp"

namespace gimbal::labs::platform {

using namespace gimbal::scene;

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3f;
using Eigen::Vector4f;

constexpr float kVehicleScale = 1.8f;  // the spacecraft's bus then encloses the rings
constexpr float kClusterSize = 0.5f;
const Vector4f kLockColor = opaque(kLockHighlight);

// A gimbal ring: its frame in the cluster's, which body axis its plane is normal to, its
// joint's axle (the one to the next body out) and the role that colours it.
struct Ring {
  Matrix3d frame;
  int normal;
  Eigen::Vector3d outerAxle;  // in the cluster frame, unit
  GimbalRole role;
  std::string label;
};

float ringRadius(std::size_t position) { return 0.7f + 0.3f * static_cast<float>(position); }

const std::shared_ptr<const Mesh>& ringMesh(std::size_t position, GimbalRole role) {
  // Four radii, innermost first, in the four role colours.
  static const std::array<std::array<std::shared_ptr<const Mesh>, 4>, 4> meshes = [] {
    std::array<std::array<std::shared_ptr<const Mesh>, 4>, 4> m;
    for (std::size_t p = 0; p < 4; ++p) {
      for (std::size_t r = 0; r < 4; ++r) {
        m[p][r] = std::make_shared<const Mesh>(
            makeTorus(ringRadius(p), 0.07f, 96, 12, roleColor(static_cast<GimbalRole>(r))));
      }
    }
    return m;
  }();
  return meshes[position][static_cast<std::size_t>(role)];
}

const std::shared_ptr<const Mesh>& clusterMesh() {
  static const std::shared_ptr<const Mesh> mesh = std::make_shared<const Mesh>(
      makeBox(Vector3f::Constant(kClusterSize), {0.75f, 0.76f, 0.80f}));
  return mesh;
}

const std::shared_ptr<const Mesh>& vehicleGhost() {
  static const std::shared_ptr<const Mesh> mesh = scene::flatSpacecraft({0.85f, 0.80f, 0.65f});
  return mesh;
}

Eigen::Matrix3d zTo(int axis) {
  return axis == 0   ? axisRotation(1, kPi / 2)
         : axis == 1 ? axisRotation(0, -kPi / 2)
                     : Matrix3d::Identity();
}

// The rings of the shown platform, innermost first.
std::vector<Ring> ringsOf(const PlatformModel& m) {
  const PlatformSample& s = m.now();
  const Matrix3d R = s.q.toActive();
  if (m.state.view == PlatformView::Three) {
    const Eigen::Vector3d& a = s.three;  // inner (azimuth), middle (pitch), outer (roll)
    const Matrix3d middle = axisRotation(2, a[0]);
    const Matrix3d outer = middle * axisRotation(1, a[1]);
    return {{middle, 0, middle.col(1), GimbalRole::Pitch, "middle gimbal"},
            {outer, 2, R.col(0), GimbalRole::OuterRoll, "outer gimbal"}};
  }
  const Eigen::Vector4d& a = s.four;  // outer roll, pitch, inner roll, azimuth
  const Matrix3d innerRoll = axisRotation(2, a[3]);
  const Matrix3d pitch = innerRoll * axisRotation(0, a[2]);
  const Matrix3d outerRoll = pitch * axisRotation(1, a[1]);
  return {{innerRoll, 1, innerRoll.col(0), GimbalRole::InnerRoll, "inner roll gimbal"},
          {pitch, 2, pitch.col(1), GimbalRole::Pitch, "pitch gimbal"},
          {outerRoll, 2, R.col(0), GimbalRole::OuterRoll, "outer roll gimbal"}};
}

void addAxle(Scene& scene, const Eigen::Vector3d& axis, float reach, const Vector4f& color,
             bool locked, const std::string& label) {
  const Vector3f a = axis.cast<float>();
  LineBatch axle = batch(kTagAxle, locked ? 5.0f : 3.0f, false);
  segment(axle, -reach * a, reach * a, locked ? kLockColor : color);
  scene.lines.push_back(std::move(axle));
  scene.labels.push_back({(reach + 0.15f) * a, label, locked ? kLockColor : color});
}

}  // namespace

Eigen::Vector3f roleColor(GimbalRole role) {
  switch (role) {
    case GimbalRole::OuterRoll:
      return {1.00f, 0.45f, 0.30f};
    case GimbalRole::Pitch:
      return {0.10f, 0.90f, 0.60f};  // bluish, apart from the inner roll's yellow for protanopes
    case GimbalRole::InnerRoll:
      return {1.00f, 0.85f, 0.20f};
    case GimbalRole::Azimuth:
      return {0.35f, 0.60f, 1.00f};
  }
  return {1, 1, 1};
}

Camera autoCamera(float aspect) {
  // From the front right, 25° up; the sphere holds the platform's rings and their axles in
  // any attitude: the subject. The vehicle around them, a ghost, may reach past the frame.
  const float reach = ringRadius(4) + 0.5f;
  return scene::frameSphere(Vector3f::Zero(), reach, Vector3f(7.0f, -8.5f, 5.0f), aspect);
}

Scene buildScene(const PlatformModel& m, const Camera& camera) {
  Scene scene;
  scene.camera = camera;
  scene::setSpaceSky(scene.environment);
  const PlatformSample& s = m.now();
  const bool four = m.state.view == PlatformView::Four;
  // At lock the outermost and innermost axles line up (three gimbals), or the pitch and
  // azimuth axles (four, with the inner roll at ±90°).
  const bool locked = four ? !s.fourRates.has_value() : s.threeLocked;

  Material lacquer;
  lacquer.specular = 0.6f;
  lacquer.shininess = 40.0f;
  scene.meshes.push_back({clusterMesh(), Eigen::Matrix4f::Identity(), lacquer});
  LineBatch triad = batch(kTagCluster, 2.5f, false);
  static const char* const kNames[3] = {"cluster x", "cluster y", "cluster z"};
  for (int k = 0; k < 3; ++k) {
    const Vector3f tip = 0.6f * Vector3f::Unit(k);
    segment(triad, Vector3f::Zero(), tip, opaque(axisColor(k)));
    scene.labels.push_back({tip, kNames[k], opaque(axisColor(k))});
  }
  scene.lines.push_back(std::move(triad));

  const std::vector<Ring> rings = ringsOf(m);
  // The innermost joint: the azimuth axle, the cluster's z.
  addAxle(scene, Eigen::Vector3d::UnitZ(), 0.8f, opaque(roleColor(GimbalRole::Azimuth)), locked,
          four ? "azimuth" : "inner (azimuth)");
  for (std::size_t i = 0; i < rings.size(); ++i) {
    const Ring& r = rings[i];
    const std::size_t position = four ? i + 1 : 2 * i + 1;
    scene.meshes.push_back({ringMesh(position, r.role),
                            placement(r.frame * zTo(r.normal), Vector3f::Zero()), lacquer, true});
    const float reach = ringRadius(position) + 0.3f;
    const bool aligned =
        locked && (four ? r.role == GimbalRole::Pitch : r.role == GimbalRole::OuterRoll);
    addAxle(scene, r.outerAxle, reach, opaque(roleColor(r.role)), aligned, r.label);
  }

  Eigen::Matrix4f vehicle = placement(s.q.toActive(), Vector3f::Zero());
  vehicle.topLeftCorner<3, 3>() *= kVehicleScale;
  Material ghost = scene::ghostMaterial();
  ghost.opacity = 0.15f;
  scene.meshes.push_back({vehicleGhost(), vehicle, ghost});
  scene.labels.push_back({s.q.toActive().cast<float>() * (kVehicleScale * scene::kNoseTip),
                          "vehicle nose", opaque(Vector3f(0.85f, 0.80f, 0.65f))});
  return scene;
}

}  // namespace gimbal::labs::platform
