// Rings you can grab (the gimbal lab's direct manipulation): which ring a pointer's ray
// touches and where, and the angle a drag turns it by about its own axle, read where the ray
// meets the plane across the axle in which the point taken moves round it. Plain geometry on
// the lab's model, so tests check it without a window.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/gimbal_model.hpp"
#include "labs/lab.hpp"

namespace gimbal::labs::gimbal_lab {

// The ring (0 outer, 1 middle, 2 inner) whose circle passes within reach of the ray, the
// nearest to the eye where several do, and the point of its circle the ray passes; none
// when the ray misses them all.
struct RingHit {
  int ring;
  Eigen::Vector3d point;
};
std::optional<RingHit> ringUnder(const GimbalModel& model, const Ray& ray);

// Where the ray meets the plane across `axle` at `height` along it from the gimbal's centre,
// as a direction from the axle in that plane; none when the ray runs along the plane, meets
// it behind the eye, or on the axle itself.
std::optional<Eigen::Vector3d> turnPlaneDirection(const Eigen::Vector3d& axle, double height,
                                                  const Ray& ray);

// The angle from `from` to `to` about `axle`, right-handed, radians in (−π, π].
double angleAbout(const Eigen::Vector3d& axle, const Eigen::Vector3d& from,
                  const Eigen::Vector3d& to);

}  // namespace gimbal::labs::gimbal_lab
