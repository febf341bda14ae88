// Camera moves for the window: orbit, pan and zoom by the mouse, the preset views, and the
// ray under the mouse (for pointing the gun on the sky). Pure functions on scene::Camera.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "scene/scene.hpp"
#include "state.hpp"

namespace gimbal::window {

enum class CameraView {
  Auto,        // the scene's own camera (AppState::autoCamera)
  Free,        // moved by the mouse
  GunnersEye,  // behind the gun, looking along the barrel; follows the gun
  Side,
  Top,
};

// Turns the eye about the target: `dx` pixels of drag yaw it about the world z axis, `dy`
// pitch it, stopping short of straight up or down so the view never flips.
scene::Camera orbit(const scene::Camera& camera, float dx, float dy);
// Slides eye and target together across the view, so the point under the mouse follows
// it (`viewportHeight` pixels span the field of view at the target's distance).
scene::Camera pan(const scene::Camera& camera, float dx, float dy, int viewportHeight);
// Moves the eye toward the target by 10% per wheel step (away for negative steps).
scene::Camera zoom(const scene::Camera& camera, float steps);

// The camera of a preset view (GunnersEye, Side or Top) for the state's scene.
scene::Camera presetCamera(CameraView view, const AppState& state);

// The world-space direction through pixel (x, y) (origin top-left) of a width×height view.
Eigen::Vector3f pixelRay(const scene::Camera& camera, float x, float y, int width, int height);

// Where that ray leaves the gunner's sky sphere (centre scene::kMountPosition, radius
// scene::kSkyRadius), as a direction from the pivot; nullopt if it misses the sphere.
std::optional<Eigen::Vector3d> skyDirection(const scene::Camera& camera, float x, float y,
                                            int width, int height);

}  // namespace gimbal::window
