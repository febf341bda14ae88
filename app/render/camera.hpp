// Camera matrices shared by the renderer and the overlay's label placement (OpenGL
// conventions: right-handed view space looking down −z, clip depth in [−w, w]).
#pragma once

#include <Eigen/Core>

#include "scene/scene.hpp"

namespace gimbal::render {

Eigen::Matrix4f viewMatrix(const scene::Camera& camera);
Eigen::Matrix4f projectionMatrix(const scene::Camera& camera, float aspect);

// Pixel position (x right, y down, origin top-left) of a world point in a width×height
// image. Returns false for points behind the near plane, which have no such position.
bool projectToPixel(const scene::Camera& camera, const Eigen::Vector3f& world, int width,
                    int height, Eigen::Vector2f& pixel);

}  // namespace gimbal::render
