// Euler's theorem drawn over the gimbal (docs/math.md §3): every rotation R is one turn by
// φ about one axis a, the eigenvector of R with eigenvalue 1. The axis through the body,
// the arc of φ about it, and a label with both.
#pragma once

#include <Eigen/Core>

#include "scene/scene.hpp"

namespace gimbal::scene {

inline constexpr const char* kTagEulerAxis = "euler-axis";

void addEulerAxis(Scene& scene, const Eigen::Matrix3d& R);

}  // namespace gimbal::scene
