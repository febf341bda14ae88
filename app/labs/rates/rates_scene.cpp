#include "labs/rates/rates_scene.hpp"

#include <cstdio>

#include "labs/camera_presets.hpp"
#include "labs/rates/rates_colors.hpp"
#include "labs/rates/rates_state.hpp"
#include "scene/draw.hpp"
#include "scene/euler_gimbal.hpp"
#include "scene/framing.hpp"

namespace gimbal::labs::rates {

using namespace gimbal::scene;

namespace {

using Eigen::Vector3f;
using Eigen::Vector4f;

const Vector4f kTrailColor{1.0f, 1.0f, 1.0f, 0.9f};
constexpr float kTrailRadius = 3.3f;  // just outside the outer ring

// A stick aircraft at attitude R: fuselage, wings and fin as lines.
void addGhost(Scene& scene, const char* tag, const Eigen::Matrix3d& R, const Vector4f& color,
              const std::string& label) {
  const Eigen::Matrix3f r = R.cast<float>();
  const auto at = [&](float x, float y, float z) {
    return Vector3f(scene::kGimbalCenter + r * Vector3f(x, y, z));
  };
  LineBatch ghost = batch(tag, 3.0f, false);
  segment(ghost, at(-1.1f, 0, 0), at(1.6f, 0, 0), color);          // fuselage
  segment(ghost, at(0.3f, -1.5f, 0), at(0.3f, 1.5f, 0), color);    // wings
  segment(ghost, at(-1.1f, -0.5f, 0), at(-1.1f, 0.5f, 0), color);  // tailplane
  segment(ghost, at(-1.1f, 0, 0), at(-1.1f, 0, 0.6f), color);      // fin
  scene.lines.push_back(std::move(ghost));
  if (!label.empty()) scene.labels.push_back({at(1.8f, 0, 0), label, color});
}

std::string ghostLabel(const char* what, double errorDeg) {
  char text[64];
  std::snprintf(text, sizeof text, "%s, off by %.1f°", what, errorDeg);
  return text;
}

}  // namespace

Camera autoCamera(float aspect) {
  // The gimbal lab's view, with room for the nose trail outside the rings.
  const Camera gimbal = scene::eulerGimbalCamera(aspect);
  return scene::frameSphere(scene::kGimbalCenter, kTrailRadius + 0.6f, gimbal.eye - gimbal.target,
                            aspect);
}

Scene buildScene(const RatesState& state, const RateSample& sample, const RatesRun& run,
                 const Camera& camera, bool errorsConcealed) {
  const Eigen::Vector3d euler = rad2deg(1.0) * sample.referenceEuler.angles;
  Scene scene = scene::eulerGimbalScene(GimbalModel::of(state.sequence, euler), camera);

  // The nose's path so far: the run's points up to now, then the exact present.
  const RatesRun::Series& series = run.series();
  std::vector<Vector3f> trail;
  for (std::size_t i = 0; i < series.t.size() && series.t[i] < sample.t; ++i) {
    trail.push_back(scene::kGimbalCenter + kTrailRadius * series.nose[i].cast<float>());
  }
  trail.push_back(scene::kGimbalCenter +
                  kTrailRadius * sample.reference.toActive().col(0).cast<float>());
  LineBatch path = batch(kTagNoseTrail, 2.5f, true);
  for (std::size_t i = 1; i < trail.size(); ++i) segment(path, trail[i - 1], trail[i], kTrailColor);
  scene.lines.push_back(std::move(path));
  scene.labels.push_back({trail.back() + Vector3f(0, 0, 0.25f), "nose", kTrailColor});

  if (sample.errRk4Deg > kGhostThresholdDeg) {
    addGhost(scene, kTagGhostRk4, sample.rk4.toActive(), kRk4Color,
             errorsConcealed ? "" : ghostLabel("quaternion RK4", sample.errRk4Deg));
  }
  if (sample.errEulerDeg > kGhostThresholdDeg) {
    addGhost(scene, kTagGhostEuler, eulerToMatrix(state.sequence, sample.eulerIntegrated),
             kEulerColor, errorsConcealed ? "" : ghostLabel("Euler-angle RK4", sample.errEulerDeg));
  }
  if (sample.errAxisAngleDeg > kGhostThresholdDeg) {
    addGhost(scene, kTagGhostAxisAngle,
             EulerParams::fromAxisAngle(sample.axisIntegrated, sample.angleIntegrated).toActive(),
             kAxisAngleColor,
             errorsConcealed ? "" : ghostLabel("axis-angle RK4", sample.errAxisAngleDeg));
  }
  return scene;
}

}  // namespace gimbal::labs::rates
