#include "render/camera.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace gimbal::render {

namespace {
constexpr float kPi = 3.14159265358979f;
}  // namespace

Eigen::Matrix4f viewMatrix(const scene::Camera& camera) {
  const Eigen::Vector3f forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3f right = forward.cross(camera.up).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  Eigen::Matrix4f view = Eigen::Matrix4f::Identity();
  view.block<1, 3>(0, 0) = right.transpose();
  view.block<1, 3>(1, 0) = up.transpose();
  view.block<1, 3>(2, 0) = -forward.transpose();
  view(0, 3) = -right.dot(camera.eye);
  view(1, 3) = -up.dot(camera.eye);
  view(2, 3) = forward.dot(camera.eye);
  return view;
}

Eigen::Matrix4f projectionMatrix(const scene::Camera& camera, float aspect) {
  const float f = 1.0f / std::tan(camera.fovYDegrees * 0.5f * kPi / 180);
  const float n = camera.nearPlane, z = camera.farPlane;
  Eigen::Matrix4f projection = Eigen::Matrix4f::Zero();
  projection(0, 0) = f / aspect;
  projection(1, 1) = f;
  projection(2, 2) = (z + n) / (n - z);
  projection(2, 3) = 2 * z * n / (n - z);
  projection(3, 2) = -1;
  return projection;
}

bool projectToPixel(const scene::Camera& camera, const Eigen::Vector3f& world, int width,
                    int height, Eigen::Vector2f& pixel) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const Eigen::Vector4f clip =
      projectionMatrix(camera, aspect) * viewMatrix(camera) * world.homogeneous();
  if (clip.w() < camera.nearPlane) return false;
  pixel.x() = (clip.x() / clip.w() * 0.5f + 0.5f) * static_cast<float>(width);
  pixel.y() = (0.5f - clip.y() / clip.w() * 0.5f) * static_cast<float>(height);
  return true;
}

}  // namespace gimbal::render
