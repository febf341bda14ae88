// The gunner lab's scene: the two-seater, the ring mount and gun at the state's azimuth
// and elevation, their axes, the line of sight, the sky dome, the velocity ellipse and the
// enemy plane. Every direction and the ellipse come from the core's GunnerMount.
#pragma once

#include <optional>

#include "core/mount.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "scene/scene.hpp"

namespace gimbal::labs::gunner {

// Tags of the line batches, so tests and tools can find them.
inline constexpr const char* kTagAzimuthAxis = "azimuth-axis";
inline constexpr const char* kTagElevationAxis = "elevation-axis";
inline constexpr const char* kTagLineOfSight = "line-of-sight";
inline constexpr const char* kTagSkyGrid = "sky-grid";
inline constexpr const char* kTagAimMark = "aim-mark";
inline constexpr const char* kTagVelocityEllipse = "velocity-ellipse";
inline constexpr const char* kTagEllipseAxes = "velocity-ellipse-axes";

// Where the scene puts the mount's pivot (the aircraft model's origin): in flight, well
// above the ground plane at z = 0.
inline const Eigen::Vector3f kMountPosition{0.0f, 0.0f, 40.0f};
// Radius of the sky hemisphere centred on the pivot, on which the aim point lies.
inline constexpr float kSkyRadius = 9.0f;
// The velocity ellipse is the core's Jacobian applied to unit joint rates, drawn this many
// metres per radian on the sky sphere's tangent plane at the aim point.
inline constexpr float kEllipseScale = 2.5f;
// How far along the target's direction the enemy plane flies, as a fraction of the sky.
inline constexpr float kTargetDistance = 0.8f * kSkyRadius;

// The core's mount at the state's angles.
GunnerMount mountOf(const GunnerState& state);
// The decimals σ2 = cos e is printed with: enough that it does not read as 0 while the
// mount still has two DOF; at the zenith (rounding leaves cos e ≈ 6e-17) three.
int cosDecimals(const GunnerMount& mount);

// How far a try-to-aim pass's gun is off its target; the scene writes the verdict beside
// the target (on target / off by x° / LOST), with or without the lessons.
struct AimFeedback {
  double errorDeg = 0.0;
  bool lost = false;
};

// With `numbersConcealed` (a lesson asks for the rate factor or the DOF) the velocity
// ellipse's caption carries no number: its σ2 = cos e would answer. `aimLit`: the pointer
// is over the aim point or the gun (or holds them), which then glow.
scene::Scene buildScene(const GunnerState& state, const scene::Camera& camera,
                        const std::optional<AimFeedback>& feedback = std::nullopt,
                        bool numbersConcealed = false, bool aimLit = false);

// From behind and beside the gun, as close as the aircraft, the gun, the aim point with
// its velocity ellipse and the target all fit a viewport of `aspect`.
scene::Camera autoCamera(const GunnerState& state, float aspect);

}  // namespace gimbal::labs::gunner
