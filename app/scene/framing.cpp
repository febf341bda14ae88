#include "scene/framing.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "core/euler.hpp"

namespace gimbal::scene {

Camera frameSphere(const Eigen::Vector3f& centre, float radius, const Eigen::Vector3f& direction,
                   float aspect) {
  Camera c;
  const float halfY = 0.5f * c.fovYDegrees * static_cast<float>(kPi) / 180.0f;
  const float halfX = std::atan(std::tan(halfY) * aspect);
  const float distance = radius / std::sin(std::min(halfX, halfY));
  c.target = centre;
  c.eye = centre + distance * direction.normalized();
  return c;
}

Camera framePoints(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& direction,
                   float aspect, float margin) {
  Eigen::AlignedBox3f box;
  for (const Eigen::Vector3f& p : points) box.extend(p);
  Camera c;
  c.target = box.center();
  const Eigen::Vector3f back = direction.normalized();
  const float tanY = std::tan(0.5f * c.fovYDegrees * static_cast<float>(kPi) / 180.0f);
  const float limitY = (1.0f - margin) * tanY, limitX = limitY * aspect;
  // The view's axes: the points' offsets along them, over their depth, must stay within
  // the limits; farther always fits better, so the least distance is found by bisection.
  const Eigen::Vector3f right = c.up.cross(back).normalized();
  const Eigen::Vector3f up = back.cross(right);
  const auto fits = [&](float distance) {
    return std::all_of(points.begin(), points.end(), [&](const Eigen::Vector3f& p) {
      const Eigen::Vector3f v = p - (c.target + distance * back);
      const float depth = -v.dot(back);
      return depth > c.nearPlane && std::abs(v.dot(right)) <= limitX * depth &&
             std::abs(v.dot(up)) <= limitY * depth;
    });
  };
  float near = 0.0f, far = 1.0f;
  while (!fits(far) && far < 1e4f) far *= 2.0f;
  for (int i = 0; i < 40; ++i) {
    const float mid = 0.5f * (near + far);
    (fits(mid) ? far : near) = mid;
  }
  c.eye = c.target + far * back;
  return c;
}

}  // namespace gimbal::scene
