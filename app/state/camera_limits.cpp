#include "state/camera_limits.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <utility>

#include "core/euler.hpp"
#include "state/json_fields.hpp"
#include "text/number_text.hpp"

namespace gimbal {

using namespace json_fields;

void checkCamera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                 const Eigen::Vector3d& up, double fovDegrees) {
  using namespace camera_limits;
  const auto range = [](double lo, double hi) {
    return "[" + numberText(lo) + ", " + numberText(hi) + "]";
  };
  for (const auto& [v, name] :
       {std::pair{&eye, "camera.eye"}, {&target, "camera.target"}, {&up, "camera.up"}}) {
    if (!v->allFinite()) throw StateError(std::string(name) + " must be finite");
  }
  if (!(fovDegrees >= kMinFovDegrees && fovDegrees <= kMaxFovDegrees)) {
    throw StateError("camera.fov must be within " + range(kMinFovDegrees, kMaxFovDegrees) +
                     " degrees, got " + numberText(fovDegrees));
  }
  if (target.cwiseAbs().maxCoeff() > kMaxTargetCoordinate) {
    throw StateError("camera.target must be within ±" + numberText(kMaxTargetCoordinate) +
                     " m in each coordinate");
  }
  const Eigen::Vector3d view = target - eye;
  const double distance = view.stableNorm();
  if (!(distance >= kMinDistance && distance <= kMaxDistance)) {
    throw StateError("camera.eye must be " + range(kMinDistance, kMaxDistance) +
                     " m from camera.target, got " + numberText(distance));
  }
  const double upLength = up.stableNorm();
  if (!(upLength >= kMinUpLength && upLength <= kMaxUpLength)) {
    throw StateError("camera.up must have a length within " + range(kMinUpLength, kMaxUpLength) +
                     ", got " + numberText(upLength));
  }
  if ((up / upLength).cross(view / distance).norm() < std::sin(deg2rad(kMinUpAngleDegrees))) {
    throw StateError("camera.up must be at least " + numberText(kMinUpAngleDegrees) +
                     " degrees off the view direction");
  }
}

}  // namespace gimbal
