// Small helpers the labs' scene builders share: placing a mesh, starting a line batch,
// adding segments, loops and arrows, and formatting an angle for a label.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "scene/meshes.hpp"
#include "scene/scene.hpp"

namespace gimbal::scene {

// A model matrix that rotates by `rotation` and then moves to `position`.
Eigen::Matrix4f placement(const Eigen::Matrix3d& rotation, const Eigen::Vector3f& position);

LineBatch batch(const char* tag, float widthPx, bool depthTested);
void segment(LineBatch& b, const Eigen::Vector3f& from, const Eigen::Vector3f& to,
             const Eigen::Vector4f& color);
// A closed polyline through `points`, as GL_LINES pairs.
void loop(LineBatch& b, const std::vector<Eigen::Vector3f>& points, const Eigen::Vector4f& color);

// A shaft from `from` to `to` with a two-stroke head, the head's strokes in the plane that
// faces `eye` so that it reads from the camera. Nothing for a zero-length arrow.
void arrow(LineBatch& b, const Eigen::Vector3f& from, const Eigen::Vector3f& to,
           const Eigen::Vector3f& eye, const Eigen::Vector4f& color);

// An arc of `angle` radians about the unit `axis` through `center`, `radius` from it,
// starting across the axis from `start` (projected into the plane of the turn; any
// direction across it when `start` lies along the axis).
void arc(LineBatch& b, const Eigen::Vector3f& center, const Eigen::Vector3d& axis,
         const Eigen::Vector3d& start, double angle, float radius, const Eigen::Vector4f& color);

Eigen::Vector4f opaque(const Color& c);

// "35.0°" for an angle in radians, with `decimals` decimals.
std::string degreesText(double radians, int decimals = 1);

}  // namespace gimbal::scene
