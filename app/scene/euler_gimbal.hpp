// The Euler gimbal as a scene, as the gimbal and rates labs show it: three nested rings
// coloured by axis, their axles (magenta and thick where they align at lock), the aircraft at
// R, its body triad, and at lock the combination that is still determined. Every angle and
// axis comes from the GimbalModel (core/gimbal_model.hpp).
#pragma once

#include "core/gimbal_model.hpp"
#include "scene/scene.hpp"

namespace gimbal::scene {

inline constexpr const char* kTagAxle = "axle";  // one per gimbal ring, outer first
inline constexpr const char* kTagBodyTriad = "body-triad";

// The centre of the gimbal (and of its aircraft).
inline const Eigen::Vector3f kGimbalCenter{0.0f, 0.0f, 4.2f};

// `showDetermined`: at lock, label the combination that is still determined (a lesson
// that asks for it keeps it back).
Scene eulerGimbalScene(const GimbalModel& model, const Camera& camera, bool showDetermined = true);

// A 3/4 view of the gimbal.
Camera eulerGimbalCamera(float aspect);

// The decimals β and its distance to lock are printed with: enough near lock that they do
// not read as the lock itself.
int middleDecimals(const GimbalModel& model);

}  // namespace gimbal::scene
