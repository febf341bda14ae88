#include "labs/gimbal/gimbal_grab.hpp"

#include <cmath>
#include <limits>

#include "scene/euler_gimbal.hpp"

namespace gimbal::labs::gimbal_lab {

namespace {

// How near the ray must pass a ring's circle to take hold of it: about half the gap between
// neighbouring rings (0.35), far more than their tubes (0.07), for a finger as much as a
// mouse.
constexpr double kReach = 0.17;
constexpr int kCirclePoints = 180;

Eigen::Vector3d centre() { return scene::kGimbalCenter.cast<double>(); }

}  // namespace

std::optional<RingHit> ringUnder(const GimbalModel& model, const Ray& ray) {
  const Eigen::Vector3d origin = ray.origin.cast<double>();
  const Eigen::Vector3d direction = ray.direction.cast<double>().normalized();
  std::optional<RingHit> nearest;
  double nearestDepth = std::numeric_limits<double>::infinity();
  for (int ring = 0; ring < 3; ++ring) {
    const scene::RingPlacement place = scene::ringPlacement(model, ring);
    const Eigen::Vector3d u = place.orientation.col(0), v = place.orientation.col(1);
    const auto pointAt = [&](double a) {
      return Eigen::Vector3d(centre() + place.radius * (std::cos(a) * u + std::sin(a) * v));
    };
    const auto missBy = [&](double a) {
      const Eigen::Vector3d p = pointAt(a) - origin;
      return (p - p.dot(direction) * direction).norm();
    };
    // The circle's samples the ray passes within reach of, the nearest to the eye; from it
    // down to where the ray passes the circle closest (a sample's neighbours are within
    // reach too), and between that sample's neighbours to the point itself.
    const double step = 2 * kPi / kCirclePoints;
    std::optional<int> taken;
    double takenDepth = nearestDepth;
    for (int k = 0; k < kCirclePoints; ++k) {
      const double depth = (pointAt(k * step) - origin).dot(direction);
      if (depth > 0.0 && depth < takenDepth && missBy(k * step) < kReach) {
        taken = k;
        takenDepth = depth;
      }
    }
    if (!taken) continue;
    int k = *taken;
    for (int moves = 0; moves < kCirclePoints; ++moves) {
      if (missBy((k + 1) * step) < missBy(k * step)) {
        ++k;
      } else if (missBy((k - 1) * step) < missBy(k * step)) {
        --k;
      } else {
        break;
      }
    }
    double low = (k - 1) * step, high = (k + 1) * step;
    for (int i = 0; i < 60; ++i) {  // golden-section search: the miss is smooth there
      const double a = high - 0.618 * (high - low), b = low + 0.618 * (high - low);
      if (missBy(a) < missBy(b)) {
        high = b;
      } else {
        low = a;
      }
    }
    nearest = RingHit{ring, pointAt((low + high) / 2)};
    nearestDepth = takenDepth;
  }
  return nearest;
}

std::optional<Eigen::Vector3d> turnPlaneDirection(const Eigen::Vector3d& axle, double height,
                                                  const Ray& ray) {
  const Eigen::Vector3d origin = ray.origin.cast<double>();
  const Eigen::Vector3d direction = ray.direction.cast<double>().normalized();
  const Eigen::Vector3d onAxle = centre() + height * axle;
  const double across = direction.dot(axle);
  if (std::abs(across) < 1e-3) return std::nullopt;  // along the plane: no one point
  const double t = (onAxle - origin).dot(axle) / across;
  if (t <= 0.0) return std::nullopt;
  const Eigen::Vector3d from = origin + t * direction - onAxle;
  if (from.norm() < 1e-9) return std::nullopt;  // on the axle: no direction
  return from.normalized();
}

double angleAbout(const Eigen::Vector3d& axle, const Eigen::Vector3d& from,
                  const Eigen::Vector3d& to) {
  return std::atan2(axle.dot(from.cross(to)), from.dot(to));
}

}  // namespace gimbal::labs::gimbal_lab
