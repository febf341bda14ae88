// Checks and repairs for 3×3 matrices typed in by users (LESSONS.md §3, worked example).
#pragma once

#include <Eigen/Core>

namespace gimbal {

// max |MᵀM − 1| over all entries: 0 for an exact rotation, about 0.007 for slide values.
double orthonormalityError(const Eigen::Matrix3d& M);

// The rotation closest to M in the Frobenius norm (polar decomposition U·Vᵀ from the SVD,
// with the sign of the last singular direction flipped if needed so that det = +1).
Eigen::Matrix3d nearestRotation(const Eigen::Matrix3d& M);

}  // namespace gimbal
