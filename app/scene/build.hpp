// Scene builders: AppState → core model → Scene. Every direction, axis, ellipse and lock
// drawn here comes from core/ (GunnerMount, eulerToMatrix, gimbalAxes, matrixToEuler).
#pragma once

#include "scene/scene.hpp"
#include "state.hpp"

namespace gimbal::scene {

// Tags of the line batches, so tests and tools can find them.
inline constexpr const char* kTagAzimuthAxis = "azimuth-axis";
inline constexpr const char* kTagElevationAxis = "elevation-axis";
inline constexpr const char* kTagLineOfSight = "line-of-sight";
inline constexpr const char* kTagSkyGrid = "sky-grid";
inline constexpr const char* kTagAimMark = "aim-mark";
inline constexpr const char* kTagVelocityEllipse = "velocity-ellipse";
inline constexpr const char* kTagEllipseAxes = "velocity-ellipse-axes";
inline constexpr const char* kTagAxle = "axle";  // one per gimbal ring, outer first
inline constexpr const char* kTagBodyTriad = "body-triad";

// Where the gunner scene puts the mount's pivot (the aircraft model's origin): in flight,
// well above the ground plane at z = 0.
inline const Eigen::Vector3f kMountPosition{0.0f, 0.0f, 40.0f};
// Radius of the sky hemisphere centred on the pivot, on which the aim point lies.
inline constexpr float kSkyRadius = 12.0f;
// The velocity ellipse is the core's Jacobian applied to unit joint rates, drawn this many
// metres per radian on the sky sphere's tangent plane at the aim point.
inline constexpr float kEllipseScale = 3.0f;
// How far along the target's direction the enemy plane flies, as a fraction of the sky.
inline constexpr float kTargetDistance = 0.8f * kSkyRadius;
// The centre of the Euler gimbal (and of its aircraft).
inline const Eigen::Vector3f kGimbalCenter{0.0f, 0.0f, 4.2f};

// Dispatches on state.scene. The camera is the scene's auto camera when
// state.autoCamera is set, state.camera otherwise.
Scene buildScene(const AppState& state);
Scene buildGunnerScene(const AppState& state);
// An unknown sequence string gives a scene with only a label saying so.
Scene buildGimbalScene(const AppState& state);

// The camera each scene uses when AppState::autoCamera is set: the whole biplane and the
// sky overhead for the gunner, a 3/4 view of the gimbal.
Camera autoCamera(SceneKind kind);

}  // namespace gimbal::scene
