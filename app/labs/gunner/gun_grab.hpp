// Aiming by hand (the gunner lab's direct manipulation): what of the gun and its aim a
// pointer's ray takes, and where a drag of it points the line of sight. Plain geometry on
// the scene's layout (gunner_scene.hpp), so tests check it without a window.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "core/mount.hpp"
#include "labs/lab.hpp"

namespace gimbal::labs::gunner {

// Where a ray from `origin` along `direction` meets the sphere of `radius` about the mount's
// pivot, as a direction from the pivot: of the two points, the one nearer the `gun`'s
// direction, which keeps a drag continuous. A ray that misses the sphere gives the sphere's
// point nearest it (its outline under the pointer), so a drag past the edge still aims the
// way it goes. What a try-to-aim pass's drags point the gun at.
Eigen::Vector3d skyDirection(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                             const Eigen::Vector3d& gun, double radius);

// How far from the pivot, along the line of sight, the ray takes it: at the aim point on
// the sky (its marker and circle) or on the gun's barrel; none when it passes both.
std::optional<double> lineOfSightUnder(const GunnerMount& mount, const Ray& ray);

// A point of the sphere of `radius` about the pivot held under the pointer. A ray through
// the sphere meets it twice, on the side facing the eye and on the far side; the hold stays
// on the side it took (the one nearer `near`, the line of sight) while the pointer moves
// over the sphere, keeps to the sphere's outline while the pointer is off it, and comes back
// on the other side: dragged past the edge, the point goes over it, as on a globe.
class SphereHold {
 public:
  SphereHold(double radius, const Ray& ray, const Eigen::Vector3d& near);
  // The point taken, and the point under `ray` now (from the pivot).
  const Eigen::Vector3d& taken() const { return taken_; }
  Eigen::Vector3d move(const Ray& ray);

 private:
  double radius_;
  bool farSide_;
  bool offSphere_ = false;
  Eigen::Vector3d taken_;
};

// The line of sight `start` (at the press) turned about the pivot as the held point turned
// from where it was taken to `now`: no jump at the first move, and the aim point, if that is
// what was taken, stays under the pointer.
Eigen::Vector3d draggedLineOfSight(const Eigen::Vector3d& start, const SphereHold& hold,
                                   const Eigen::Vector3d& now);

}  // namespace gimbal::labs::gunner
