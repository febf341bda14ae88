// The rates lab's scene: the body at the reference attitude inside its three gimbal rings
// (the Euler gimbal's own scene, at the reference's Euler angles, so the rings whip round
// near lock), the trail of its nose, and stick ghosts of the two other integrations where
// they have drifted visibly away from it.
#pragma once

#include "labs/rates/rates_run.hpp"
#include "scene/scene.hpp"

namespace gimbal::labs::rates {

inline constexpr const char* kTagNoseTrail = "nose-trail";
inline constexpr const char* kTagGhostRk4 = "ghost-rk4";
inline constexpr const char* kTagGhostEuler = "ghost-euler";
inline constexpr const char* kTagGhostAxisAngle = "ghost-axis-angle";

// A ghost is drawn once its attitude is this far from the reference's.
inline constexpr double kGhostThresholdDeg = 0.5;

// With `errorsConcealed` (a lesson asks which integration went wrong) the ghosts carry no
// labels: the labels name the integration and its error.
scene::Scene buildScene(const RatesState& state, const RateSample& sample, const RatesRun& run,
                        const scene::Camera& camera, bool errorsConcealed);

// The gimbal's 3/4 view, framed for the rates lab's panels.
scene::Camera autoCamera(float aspect);

}  // namespace gimbal::labs::rates
