// The interpolation lab's scene: the spacecraft on each shown path at the time shown (with
// all three, slerp's in its livery and the other two as translucent ghosts), a faint sphere
// with the trails of the nose and of a panel tip along each path so far, the attitudes A and
// B marked where their nose and panel point, and slerp's fixed turn axis.
#pragma once

#include "labs/interpolate/interpolate_run.hpp"
#include "scene/scene.hpp"

namespace gimbal::labs::interpolate {

// Tags of the trails ("nose-slerp", "panel-euler", ...) and of slerp's axis.
std::string trailTag(const char* point, Interpolation method);
inline constexpr const char* kTagSlerpAxis = "slerp-axis";

// The trails lie on a sphere of this radius around the body's centre.
inline constexpr float kTrailRadius = 3.3f;

// Each path's colour, in the scene and in the panels.
Eigen::Vector3f methodColor(Interpolation method);

scene::Scene buildScene(const InterpolateModel& model, const scene::Camera& camera);

// A 3/4 view of the trails' sphere from above, framed for a viewport of `aspect`.
scene::Camera autoCamera(float aspect);

}  // namespace gimbal::labs::interpolate
