// The models the gunner's and the gimbal's scenes share, each built once on first use and
// shared by every Scene: the two-seater biplane (biplane_parts.hpp) with its gunner's ring
// mount and gun, the enemy target, and the gimbal's rings with the two-seater inside them.
// Aircraft frame: x forward (nose), y left, z up.
#pragma once

#include <array>
#include <memory>

#include "scene/meshes.hpp"

namespace gimbal::scene {

// Colours of the Euler gimbal: a ring (and its axle) turning about X is red, Y green,
// Z blue. At gimbal lock the two aligned axles take `kLockHighlight`, which nothing else
// in a scene uses.
Color axisColor(int axis);
// A ring's own shade of its axis colour: the inner ring (0 outer, 1 middle, 2 inner) is
// lighter, so the outer and inner rings of a proper Euler sequence (both Z in Z-X-Z)
// still look apart.
Color ringColor(int ring, int axis);
inline const Color kLockHighlight{1.0f, 0.10f, 0.90f};

// The gimbal's nested ring radii, outer to inner. The gimbal aircraft fits inside the
// inner one.
inline constexpr std::array<float, 3> kGimbalRingRadius{2.7f, 2.35f, 2.0f};

// The gun is drawn this many times life size: at the scale of the whole aircraft a true
// Lewis gun is only a few pixels, and it is the subject of the lesson.
inline constexpr float kGunScale = 2.5f;
// Distance from the gun's trunnion (the mount's pivot) to its muzzle, along the barrel.
inline constexpr float kGunMuzzle = 0.88f * kGunScale;

struct Models {
  // The friendly two-seater without its gun mount. Its origin is the gunner mount's
  // pivot, where the azimuth axis meets the elevation axis, above the rear cockpit.
  std::shared_ptr<const Mesh> biplane;
  // The Scarff-like ring and the yoke on it, in the ring's frame (origin at the pivot,
  // x the ring's forward direction): turns with the azimuth.
  std::shared_ptr<const Mesh> mountRing;
  // The Lewis-like gun with barrel along +x and its trunnion at the origin: turns with
  // the azimuth and then the elevation.
  std::shared_ptr<const Mesh> gun;
  // A smaller, red enemy biplane with crosses, centred on its origin, nose along +x.
  std::shared_ptr<const Mesh> enemy;
  // The two-seater with its gun, scaled and centred to sit inside the inner gimbal ring.
  std::shared_ptr<const Mesh> gimbalAircraft;
  // The gimbal's rings, [ring 0 = outer .. 2 = inner][axis X/Y/Z], each a torus around its
  // local z axis.
  std::array<std::array<std::shared_ptr<const Mesh>, 3>, 3> gimbalRings;
  // The axle pins of each ring along its local ±z, reaching out to the next ring out (or
  // beyond the outer ring): [ring][axis X/Y/Z, or 3 = the lock highlight].
  std::array<std::array<std::shared_ptr<const Mesh>, 4>, 3> gimbalPins;
  // A small sphere marking the aim point on the sky.
  std::shared_ptr<const Mesh> marker;
};

const Models& models();

}  // namespace gimbal::scene
