#include "labs/gunner/gunner_scene.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "core/euler.hpp"
#include "core/mount.hpp"
#include "labs/camera_presets.hpp"
#include "labs/gunner/aim_exercise.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "scene/draw.hpp"
#include "scene/framing.hpp"
#include "scene/models.hpp"
#include "text/number_text.hpp"
#include "ui/widgets.hpp"

namespace gimbal::labs::gunner {

using namespace gimbal::scene;

namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector4f;

const Vector4f kAzimuthColor{0.30f, 0.60f, 1.00f, 1.0f};
const Vector4f kElevationColor{1.00f, 0.60f, 0.10f, 1.0f};
const Vector4f kSightColor{1.00f, 0.22f, 0.18f, 1.0f};
const Vector4f kSkyGridColor{1.00f, 1.00f, 1.00f, 0.45f};
const Vector4f kEllipseColor{1.00f, 0.85f, 0.10f, 1.0f};

// The auto camera looks from this far round from straight behind the gun, and this high.
constexpr double kCameraSideDeg = 65.0;
constexpr double kCameraElevationDeg = 30.0;
constexpr float kFramingMargin = 0.04f;

Eigen::AlignedBox3f boundsOf(const Mesh& mesh) {
  Eigen::AlignedBox3f box;
  for (const Vertex& v : mesh.vertices) box.extend(v.position);
  return box;
}

// The point of the sky sphere at azimuth/elevation, through the core's line of sight.
Vector3f skyPoint(double azimuth, double elevation, float radius) {
  return kMountPosition + radius * GunnerMount{azimuth, elevation}.lineOfSight().cast<float>();
}

// The elevations are written along the meridian on the dome's right-hand edge as the
// camera sees it.
void addSkyGrid(Scene& scene) {
  const Vector3f toEye = scene.camera.eye - kMountPosition;
  const double labelAzimuth = std::atan2(toEye.y(), toEye.x()) + kPi / 2;
  LineBatch grid = batch(kTagSkyGrid, 1.5f, true);
  constexpr int kMeridians = 12, kParallels = 6, kSteps = 72;
  for (int m = 0; m < kMeridians; ++m) {
    const double a = 2 * kPi * m / kMeridians;
    for (int i = 0; i < kSteps / 4; ++i) {  // horizon to zenith
      segment(grid, skyPoint(a, kPi / 2 * i / (kSteps / 4), kSkyRadius),
              skyPoint(a, kPi / 2 * (i + 1) / (kSteps / 4), kSkyRadius), kSkyGridColor);
    }
  }
  for (int p = 0; p < kParallels; ++p) {
    const double e = kPi / 2 * p / kParallels;
    std::vector<Vector3f> circle;
    for (int i = 0; i < kSteps; ++i)
      circle.push_back(skyPoint(2 * kPi * i / kSteps, e, kSkyRadius));
    loop(grid, circle, kSkyGridColor);
  }
  scene.lines.push_back(std::move(grid));
  for (int p = 1; p < kParallels; ++p) {
    const double e = kPi / 2 * p / kParallels;
    scene.labels.push_back(
        {skyPoint(labelAzimuth, e, kSkyRadius), degreesText(e), {1, 1, 1, 0.8f}, true});
  }
}

}  // namespace

GunnerMount mountOf(const GunnerState& s) {
  return {deg2rad(s.azimuthDeg), deg2rad(s.elevationDeg)};
}

int cosDecimals(const GunnerMount& mount) {
  return mount.effectiveDof() == 2 ? decimalsApart(mount.singularValues()[1], 3) : 3;
}

Camera autoCamera(const GunnerState& state, float aspect) {
  const GunnerMount mount = mountOf(state);
  // Behind the gun and to its side, above it: the gun seen long, its aim beyond it.
  const double around = mount.azimuth + kPi - deg2rad(kCameraSideDeg);
  const double up = deg2rad(kCameraElevationDeg);
  const Vector3f direction(static_cast<float>(std::cos(up) * std::cos(around)),
                           static_cast<float>(std::cos(up) * std::sin(around)),
                           static_cast<float>(std::sin(up)));
  std::vector<Vector3f> subject;
  const Eigen::AlignedBox3f aircraft = boundsOf(*models().biplane);
  for (int corner = 0; corner < 8; ++corner) {
    subject.push_back(kMountPosition +
                      aircraft.corner(static_cast<Eigen::AlignedBox3f::CornerType>(corner)));
  }
  // The aim point with its ellipse and, above it, the caption, wherever the elevation puts
  // them at this azimuth, from the horizon (or the gun's elevation below it) to the zenith:
  // the camera holds still while the elevation changes (a sweep, a slider dragged), so that
  // only the gun moves, and the renderer keeps the sky and both aircraft from frame to frame.
  constexpr int kArcSteps = 18;  // 5° apart: the ellipse's margin covers the arc between
  const double lowest = std::min(mount.elevation, 0.0);
  for (int i = 0; i <= kArcSteps; ++i) {
    const GunnerMount along{mount.azimuth, lowest + (kPi / 2 - lowest) * i / kArcSteps};
    const Vector3f aim = kMountPosition + kSkyRadius * along.lineOfSight().cast<float>();
    const Eigen::Matrix<double, 3, 2> J = along.jacobian();
    for (int k = 0; k < 2; ++k) {
      for (const float sign : {1.0f, -1.0f}) {
        subject.push_back(aim + sign * 1.4f * kEllipseScale * J.col(k).cast<float>());
      }
    }
  }
  if (state.target.show) {
    const GunnerMount target{deg2rad(state.target.azimuthDeg), deg2rad(state.target.elevationDeg)};
    const Vector3f where = kMountPosition + kTargetDistance * target.lineOfSight().cast<float>();
    for (const Vector3f& offset : {Vector3f(1.5f, 1.5f, 1.5f), Vector3f(-1.5f, -1.5f, -1.5f)}) {
      subject.push_back(where + offset);
    }
  }
  return scene::framePoints(subject, direction, aspect, kFramingMargin);
}

namespace {

// The target's label: its name, or during a pass how well the gun holds it.
Label targetLabel(const Vector3f& where, const std::optional<AimFeedback>& feedback) {
  const Vector3f at = where + Vector3f(0, 0, 1.0f);
  if (!feedback) return {at, "target", {1.0f, 0.55f, 0.5f, 1.0f}};
  char text[48];
  if (feedback->lost) {
    std::snprintf(text, sizeof text, "LOST: off by %.0f°", feedback->errorDeg);
    return {at, text, {1.0f, 0.30f, 0.25f, 1.0f}};
  }
  if (feedback->errorDeg <= kOnTargetDeg) return {at, "on target", {0.35f, 0.90f, 0.40f, 1.0f}};
  std::snprintf(text, sizeof text, "off by %.1f°", feedback->errorDeg);
  return {at, text, {1.0f, 0.72f, 0.20f, 1.0f}};
}

}  // namespace

Scene buildScene(const GunnerState& state, const Camera& camera,
                 const std::optional<AimFeedback>& feedback, bool numbersConcealed, bool aimLit) {
  const Models& lib = models();
  Scene scene;
  scene.camera = camera;
  const GunnerMount mount = mountOf(state);
  const Vector3f pivot = kMountPosition;

  // The transform chain of the mount, from the core's own vectors: the gun's frame has
  // the line of sight d as its barrel (x), ∂d/∂e (unit length) as its up (z) and their
  // cross product as its trunnion (y); the ring keeps that horizontal trunnion axis and
  // the azimuth axis. At e = 90° the ring is still defined, since ∂d/∂e never vanishes.
  const Vector3d d = mount.lineOfSight();
  const Eigen::Matrix<double, 3, 2> J = mount.jacobian();
  const Vector3d gunUp = J.col(1).normalized();
  const Vector3d side = gunUp.cross(d);
  Eigen::Matrix3d gunFrame, ringFrame;
  gunFrame << d, side, gunUp;
  ringFrame << side.cross(mount.azimuthAxis()), side, mount.azimuthAxis();

  Material paint;
  paint.specular = 0.15f;
  paint.shininess = 16.0f;
  Material metal;
  metal.specular = 0.7f;
  metal.shininess = 48.0f;
  Material gunMetal = metal;
  if (aimLit) gunMetal.emissive = 0.45f;
  scene.meshes.push_back({lib.biplane, placement(Eigen::Matrix3d::Identity(), pivot), paint, true});
  // The target before the mount's moving parts: as the gun sweeps, the renderer keeps what it
  // drew up to the first mesh that changed (Renderer::draw), both aircraft with the sky.
  std::optional<Vector3f> targetAt;
  if (state.target.show) {
    const GunnerMount target{deg2rad(state.target.azimuthDeg), deg2rad(state.target.elevationDeg)};
    // Flying level, across the line of sight: nose along the target's elevation axis.
    const Vector3d forward = target.elevationAxis();
    Eigen::Matrix3d attitude;
    attitude << forward, target.azimuthAxis().cross(forward), target.azimuthAxis();
    targetAt = pivot + kTargetDistance * target.lineOfSight().cast<float>();
    scene.meshes.push_back({lib.enemy, placement(attitude, *targetAt), paint, true});
  }
  scene.meshes.push_back({lib.mountRing, placement(ringFrame, pivot), metal, true});
  scene.meshes.push_back({lib.gun, placement(gunFrame, pivot), gunMetal, true});

  // Axes and the line of sight, on top of everything.
  LineBatch azimuthAxis = batch(kTagAzimuthAxis, 3.0f, false);
  const Vector3f up = mount.azimuthAxis().cast<float>();
  // Drawn on top, so where the gun stands steep the axis leaves its length free.
  const float clear = std::abs(std::sin(mount.elevation)) > 0.9 ? kGunMuzzle + 0.3f : 0.0f;
  segment(azimuthAxis, pivot - 1.2f * up, pivot, kAzimuthColor);
  segment(azimuthAxis, pivot + clear * up, pivot + (clear + 3.5f) * up, kAzimuthColor);
  scene.lines.push_back(std::move(azimuthAxis));
  scene.labels.push_back({pivot + (clear + 3.7f) * up, "azimuth axis", kAzimuthColor});

  LineBatch elevationAxis = batch(kTagElevationAxis, 3.0f, false);
  const Vector3f across = mount.elevationAxis().cast<float>();
  segment(elevationAxis, pivot - 1.6f * across, pivot + 1.6f * across, kElevationColor);
  scene.lines.push_back(std::move(elevationAxis));
  scene.labels.push_back({pivot + 1.8f * across, "elevation axis", kElevationColor});

  const Vector3f sight = d.cast<float>();
  const Vector3f aim = pivot + kSkyRadius * sight;
  // From the muzzle on, so the line drawn on top does not hide the gun.
  LineBatch lineOfSight = batch(kTagLineOfSight, 3.5f, false);
  segment(lineOfSight, pivot + kGunMuzzle * sight, aim, kSightColor);
  scene.lines.push_back(std::move(lineOfSight));
  scene.labels.push_back({pivot + 0.55f * kSkyRadius * sight, "line of sight", kSightColor});

  addSkyGrid(scene);

  // The aim point: a marker and a small circle in the sky's tangent plane there.
  Material glow;
  glow.emissive = 1.0f;
  scene.meshes.push_back({lib.marker, placement(Eigen::Matrix3d::Identity(), aim), glow, true});
  const Vector3f tangentUp = gunUp.cast<float>(), tangentSide = side.cast<float>();
  LineBatch aimMark = batch(kTagAimMark, aimLit ? 4.0f : 2.0f, false);
  std::vector<Vector3f> circle;
  for (int i = 0; i < 32; ++i) {
    const float t = 2 * static_cast<float>(kPi) * static_cast<float>(i) / 32;
    circle.push_back(aim + 0.7f * (std::cos(t) * tangentSide + std::sin(t) * tangentUp));
  }
  loop(aimMark, circle, aimLit ? Vector4f(1, 1, 1, 1) : kEllipseColor);
  scene.lines.push_back(std::move(aimMark));

  // The velocity ellipse: J applied to the unit circle of joint rates (ȧ, ė), semi-axes
  // 1 along the elevation direction and cos e along the azimuth direction.
  LineBatch ellipse = batch(kTagVelocityEllipse, 3.5f, false);
  std::vector<Vector3f> rim;
  for (int i = 0; i < 96; ++i) {
    const double t = 2 * kPi * i / 96;
    const Vector3d rate = J * Eigen::Vector2d(std::cos(t), std::sin(t));
    rim.push_back(aim + kEllipseScale * rate.cast<float>());
  }
  loop(ellipse, rim, kEllipseColor);
  scene.lines.push_back(std::move(ellipse));
  LineBatch ellipseAxes = batch(kTagEllipseAxes, 1.5f, false);
  for (int k = 0; k < 2; ++k) {
    const Vector3f axis = kEllipseScale * J.col(k).cast<float>();
    segment(ellipseAxes, aim - axis, aim + axis, kEllipseColor);
  }
  scene.lines.push_back(std::move(ellipseAxes));
  char caption[64];
  const double sigma2 = mount.singularValues()[1];
  if (numbersConcealed) {
    std::snprintf(caption, sizeof caption, "velocity ellipse");
  } else {
    std::snprintf(caption, sizeof caption, "velocity ellipse 1 × %.*f (cos e)", cosDecimals(mount),
                  sigma2);
  }
  scene.labels.push_back({aim + 1.25f * kEllipseScale * tangentUp, caption, kEllipseColor});

  if (targetAt) scene.labels.push_back(targetLabel(*targetAt, feedback));

  return scene;
}

}  // namespace gimbal::labs::gunner
