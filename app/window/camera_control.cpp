#include "window/camera_control.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "core/euler.hpp"
#include "labs/state_file.hpp"
#include "render/camera.hpp"

namespace gimbal::window {

namespace {

constexpr float kDegreesPerPixel = 0.3f;
constexpr float kMaxPitchDeg = 89.0f;  // short of the poles, where "up" would be undefined

// The eye at `distance` from the target along `direction` (unit), with the distance kept a
// little inside the state's limits, so that the float eye never rounds out of them.
Eigen::Vector3f placeEye(const Eigen::Vector3f& target, const Eigen::Vector3f& direction,
                         double distance) {
  const double d =
      std::clamp(distance, camera_limits::kMinDistance * 1.01, camera_limits::kMaxDistance * 0.99);
  return target + direction * static_cast<float>(d);
}

}  // namespace

scene::Camera orbit(const scene::Camera& camera, float dx, float dy) {
  scene::Camera c = camera;
  const Eigen::Vector3f offset = camera.eye - camera.target;
  const float distance = offset.norm();
  float yaw = std::atan2(offset.y(), offset.x());
  float pitch = std::asin(std::clamp(offset.z() / distance, -1.0f, 1.0f));
  yaw -= static_cast<float>(deg2rad(dx * kDegreesPerPixel));
  pitch += static_cast<float>(deg2rad(dy * kDegreesPerPixel));
  const float limit = static_cast<float>(deg2rad(kMaxPitchDeg));
  pitch = std::clamp(pitch, -limit, limit);
  c.eye = placeEye(camera.target,
                   Eigen::Vector3f(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw),
                                   std::sin(pitch)),
                   distance);
  c.up = Eigen::Vector3f::UnitZ();
  return c;
}

scene::Camera pan(const scene::Camera& camera, float dx, float dy, int viewportHeight) {
  scene::Camera c = camera;
  const Eigen::Vector3f forward = (camera.target - camera.eye).normalized();
  const Eigen::Vector3f right = forward.cross(camera.up).normalized();
  const Eigen::Vector3f up = right.cross(forward);
  const float distance = (camera.target - camera.eye).norm();
  const float metresPerPixel = 2.0f * distance *
                               std::tan(static_cast<float>(deg2rad(camera.fovYDegrees * 0.5))) /
                               static_cast<float>(std::max(viewportHeight, 1));
  const Eigen::Vector3f shift = (-dx * right + dy * up) * metresPerPixel;
  // The target stays within the state's limits; the eye keeps its place relative to it.
  const float bound = static_cast<float>(camera_limits::kMaxTargetCoordinate);
  c.target = (camera.target + shift).cwiseMax(-bound).cwiseMin(bound);
  c.eye = c.target + (camera.eye - camera.target);
  return c;
}

scene::Camera zoom(const scene::Camera& camera, float steps) {
  scene::Camera c = camera;
  const Eigen::Vector3f offset = camera.eye - camera.target;
  if (offset.norm() == 0.0f) return c;  // no direction to move along
  // 10% a step, within the distances a state may hold, however far the wheel turns.
  c.eye = placeEye(camera.target, offset.normalized(),
                   offset.norm() * std::pow(0.9, static_cast<double>(steps)));
  return c;
}

Eigen::Vector3f pixelRay(const scene::Camera& camera, float x, float y, int width, int height) {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  const Eigen::Matrix4f inverse =
      (render::projectionMatrix(camera, aspect) * render::viewMatrix(camera)).inverse();
  const float ndcX = 2.0f * x / static_cast<float>(width) - 1.0f;
  const float ndcY = 1.0f - 2.0f * y / static_cast<float>(height);
  const Eigen::Vector4f nearPoint = inverse * Eigen::Vector4f(ndcX, ndcY, -1.0f, 1.0f);
  const Eigen::Vector4f farPoint = inverse * Eigen::Vector4f(ndcX, ndcY, 1.0f, 1.0f);
  return (farPoint.head<3>() / farPoint.w() - nearPoint.head<3>() / nearPoint.w()).normalized();
}

}  // namespace gimbal::window
