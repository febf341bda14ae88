#include "scene/draw.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/euler.hpp"

namespace gimbal::scene {

Eigen::Matrix4f placement(const Eigen::Matrix3d& rotation, const Eigen::Vector3f& position) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = rotation.cast<float>();
  m.topRightCorner<3, 1>() = position;
  return m;
}

LineBatch batch(const char* tag, float widthPx, bool depthTested) {
  LineBatch b;
  b.tag = tag;
  b.widthPx = widthPx;
  b.depthTested = depthTested;
  return b;
}

void segment(LineBatch& b, const Eigen::Vector3f& from, const Eigen::Vector3f& to,
             const Eigen::Vector4f& color) {
  b.vertices.push_back({from, color});
  b.vertices.push_back({to, color});
}

void loop(LineBatch& b, const std::vector<Eigen::Vector3f>& points, const Eigen::Vector4f& color) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    segment(b, points[i], points[(i + 1) % points.size()], color);
  }
}

void arrow(LineBatch& b, const Eigen::Vector3f& from, const Eigen::Vector3f& to,
           const Eigen::Vector3f& eye, const Eigen::Vector4f& color) {
  const Eigen::Vector3f shaft = to - from;
  const float length = shaft.norm();
  if (length == 0.0f) return;
  const Eigen::Vector3f along = shaft / length;
  Eigen::Vector3f across = along.cross(eye - to);
  // Seen end-on, any direction across the shaft will do.
  if (across.norm() < 1e-6f * length) across = along.unitOrthogonal();
  const float head = std::min(0.3f, 0.3f * length);
  const Eigen::Vector3f back = to - head * along, side = 0.5f * head * across.normalized();
  segment(b, from, to, color);
  segment(b, to, back + side, color);
  segment(b, to, back - side, color);
}

void arc(LineBatch& b, const Eigen::Vector3f& center, const Eigen::Vector3d& axis,
         const Eigen::Vector3d& start, double angle, float radius, const Eigen::Vector4f& color) {
  Eigen::Vector3d u = start - start.dot(axis) * axis;
  if (u.norm() < 1e-6) u = axis.unitOrthogonal();
  u.normalize();
  const Eigen::Vector3d v = axis.cross(u);
  const auto point = [&](double a) {
    return Eigen::Vector3f(center + radius * (std::cos(a) * u + std::sin(a) * v).cast<float>());
  };
  const int pieces = std::max(2, static_cast<int>(std::ceil(std::abs(angle) / 0.08)));
  for (int n = 0; n < pieces; ++n) {
    segment(b, point(angle * n / pieces), point(angle * (n + 1) / pieces), color);
  }
}

Eigen::Vector4f opaque(const Color& c) { return {c.x(), c.y(), c.z(), 1.0f}; }

std::string degreesText(double radians, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f°", decimals, rad2deg(radians));
  return text;
}

}  // namespace gimbal::scene
