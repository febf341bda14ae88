// Cameras that frame a subject in a viewport of a given aspect, whatever its shape.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scene/camera.hpp"

namespace gimbal::scene {

// A camera looking at the sphere (`centre`, `radius`) from `direction` (from the centre
// toward the eye), as close as the sphere fits both the vertical field of view and the
// horizontal one of a viewport of `aspect`: the subject fills the view whatever its shape.
Camera frameSphere(const Eigen::Vector3f& centre, float radius, const Eigen::Vector3f& direction,
                   float aspect);

// A camera looking from `direction` (toward the eye) at the centre of the points' box, as
// close as all the points fit the fields of view of a viewport of `aspect`, keeping
// `margin` of each half-field free.
Camera framePoints(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& direction,
                   float aspect, float margin = 0.08f);

}  // namespace gimbal::scene
