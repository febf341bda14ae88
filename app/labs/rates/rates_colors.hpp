// The colours of the three integrations that drift, the same for their ghosts in the scene and
// their readouts and curves in the panel, so that a student matches a ghost to its number.
#pragma once

#include <Eigen/Core>

namespace gimbal::labs::rates {

inline const Eigen::Vector4f kRk4Color{0.30f, 0.95f, 1.00f, 1.0f};
inline const Eigen::Vector4f kEulerColor{1.00f, 0.55f, 0.10f, 1.0f};
// Violet darker than the cyan, so the two stay apart with a red–green deficiency.
inline const Eigen::Vector4f kAxisAngleColor{0.60f, 0.30f, 1.00f, 1.0f};

}  // namespace gimbal::labs::rates
