#include "labs/gunner/gun_grab.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "labs/gunner/gunner_scene.hpp"
#include "scene/models.hpp"

namespace gimbal::labs::gunner {

namespace {

// How near the ray must pass to take hold: the aim point's circle (0.7 m) with a margin for
// a finger, and the barrel a little more than its drawn thickness.
constexpr double kAimReach = 1.0;
constexpr double kBarrelReach = 0.35;
// A barrel taken nearer the pivot than this turns as if taken here: close to the pivot a
// pixel would swing the gun far.
constexpr double kShortestLever = 0.4 * scene::kGunMuzzle;

Eigen::Vector3d pivot() { return kMountPosition.cast<double>(); }

// The ray's nearest approach to the segment [a, b]: how far off it passes, and where along
// the segment (0..1).
struct Approach {
  double miss, along;
};
Approach approach(const Ray& ray, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d o = ray.origin.cast<double>();
  const Eigen::Vector3d d = ray.direction.cast<double>().normalized();
  const Eigen::Vector3d u = b - a, w = a - o;
  // Minimise |a + s·u − (o + t·d)| over s in [0, 1], t ≥ 0, with t at its optimum for each s.
  const double uu = u.dot(u), ud = u.dot(d), uw = u.dot(w), dw = d.dot(w);
  const double denominator = uu - ud * ud;
  double s = denominator > 1e-12 ? (ud * dw - uw) / denominator : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  const Eigen::Vector3d p = a + s * u;
  const double t = std::max(0.0, (p - o).dot(d));
  return {(p - (o + t * d)).norm(), s};
}

// Where the ray meets the sphere of `radius` about the pivot: the distances along it of the
// points (relative to the pivot) where it enters and leaves, or its nearest approach when
// it misses (the sphere's outline under the pointer).
struct SphereCrossing {
  bool meets;
  Eigen::Vector3d from, direction;  // the ray's origin from the pivot, its unit direction
  double enter, leave;              // when it meets; else both the nearest approach
  Eigen::Vector3d at(double t) const { return from + t * direction; }
};
SphereCrossing crossSphere(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                           double radius) {
  SphereCrossing c{false, origin.cast<double>() - pivot(), direction.normalized().cast<double>(),
                   0.0, 0.0};
  // |from + t·dir|² = R²
  const double b = c.from.dot(c.direction);
  const double discriminant = b * b - (c.from.squaredNorm() - radius * radius);
  if (discriminant < 0.0) {
    c.enter = c.leave = std::max(-b, 0.0);
    return c;
  }
  c.meets = true;
  c.enter = -b - std::sqrt(discriminant);
  c.leave = -b + std::sqrt(discriminant);
  return c;
}

}  // namespace

Eigen::Vector3d skyDirection(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                             const Eigen::Vector3d& gun, double radius) {
  const SphereCrossing c = crossSphere(origin, direction, radius);
  if (!c.meets || c.enter <= 0.0) return c.at(c.leave);  // missed, or the eye inside
  const Eigen::Vector3d enter = c.at(c.enter), leave = c.at(c.leave);
  return enter.dot(gun) > leave.dot(gun) ? enter : leave;
}

std::optional<double> lineOfSightUnder(const GunnerMount& mount, const Ray& ray) {
  const Eigen::Vector3d d = mount.lineOfSight();
  const Eigen::Vector3d aim = pivot() + double(kSkyRadius) * d;
  if (approach(ray, aim, aim).miss < kAimReach) return double(kSkyRadius);
  const Approach barrel = approach(ray, pivot(), pivot() + double(scene::kGunMuzzle) * d);
  if (barrel.miss < kBarrelReach) return std::max(barrel.along * scene::kGunMuzzle, kShortestLever);
  return std::nullopt;
}

SphereHold::SphereHold(double radius, const Ray& ray, const Eigen::Vector3d& near)
    : radius_(radius) {
  const SphereCrossing c = crossSphere(ray.origin, ray.direction, radius);
  // With the eye inside the sphere (the gunner's eye) only the far side is ahead of it.
  farSide_ = !c.meets || c.enter <= 0.0 || c.at(c.leave).dot(near) > c.at(c.enter).dot(near);
  taken_ = c.at(farSide_ ? c.leave : c.enter);
}

Eigen::Vector3d SphereHold::move(const Ray& ray) {
  const SphereCrossing c = crossSphere(ray.origin, ray.direction, radius_);
  if (!c.meets) {
    offSphere_ = true;
    return c.at(c.leave);
  }
  if (c.enter <= 0.0) return c.at(c.leave);
  if (offSphere_) farSide_ = !farSide_;  // back from over the edge
  offSphere_ = false;
  return c.at(farSide_ ? c.leave : c.enter);
}

Eigen::Vector3d draggedLineOfSight(const Eigen::Vector3d& start, const SphereHold& hold,
                                   const Eigen::Vector3d& now) {
  return Eigen::Quaterniond::FromTwoVectors(hold.taken(), now) * start;
}

}  // namespace gimbal::labs::gunner
