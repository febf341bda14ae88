// Aiming by hand: the pointer takes the aim point or the gun's barrel, and a drag points the
// line of sight where the pointer goes, the mount following by aimAt; across the zenith a
// small move of the aim swings the ring half a turn (the lost degree of freedom, felt by
// hand); the aim stays on the side of the sky it was taken on until dragged over the edge;
// Shift snaps to 5°; a try-to-aim pass keeps its own drags.
#include "labs/gunner/gun_grab.hpp"

#include <gtest/gtest.h>

#include "core/euler.hpp"
#include "labs/gunner/gunner_lab.hpp"
#include "labs/gunner/gunner_scene.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "scene/models.hpp"

namespace gimbal::labs::gunner {
namespace {

Eigen::Vector3d sight(double azimuthDeg, double elevationDeg) {
  return GunnerMount{deg2rad(azimuthDeg), deg2rad(elevationDeg)}.lineOfSight();
}

// A camera 30 m from the pivot in the direction of azimuth/elevation, looking at it: the
// sky's points within 90° of that direction face it.
scene::Camera cameraFrom(double azimuthDeg, double elevationDeg) {
  scene::Camera c;
  c.target = kMountPosition;
  c.eye = kMountPosition + 30.0f * sight(azimuthDeg, elevationDeg).cast<float>();
  return c;
}

AppState gunnerAt(double azimuthDeg, double elevationDeg,
                  std::optional<scene::Camera> camera = std::nullopt) {
  AppState s;
  s.camera = camera;
  s.lab = "gunner";
  GunnerState& g = s.section<GunnerState>();
  g.azimuthDeg = azimuthDeg;
  g.elevationDeg = elevationDeg;
  g.target.show = false;
  return s;
}

// The ray from `camera`'s eye through the point `radius` from the pivot along the line of
// sight at azimuth/elevation.
Ray rayTo(const scene::Camera& camera, double radius, double azimuthDeg, double elevationDeg) {
  const Eigen::Vector3f p =
      kMountPosition + static_cast<float>(radius) * sight(azimuthDeg, elevationDeg).cast<float>();
  return {camera.eye, (p - camera.eye).normalized()};
}

// Takes the line of sight `radius` out from the pivot and drags it to where it points at
// the given angles, in `moves` equal steps of the pointer along the great circle between.
void aimByHand(GunnerLab& lab, AppState& s, double radius, double toAzimuthDeg,
               double toElevationDeg, bool snap = false, int moves = 4) {
  const scene::Camera camera = lab.cameraFor(s, 16.0f / 9);  // held still while dragging
  const GunnerState& g = s.section<GunnerState>();
  const Eigen::Vector3d from = sight(g.azimuthDeg, g.elevationDeg);
  const Eigen::Vector3d to = sight(toAzimuthDeg, toElevationDeg);
  ASSERT_TRUE(lab.grab(s, rayTo(camera, radius, g.azimuthDeg, g.elevationDeg)));
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(from, to);
  for (int k = 1; k <= moves; ++k) {
    const Eigen::Vector3d d = Eigen::Quaterniond::Identity().slerp(double(k) / moves, turn) * from;
    const Eigen::Vector3f p = kMountPosition + static_cast<float>(radius) * d.cast<float>();
    lab.drag(s, {camera.eye, (p - camera.eye).normalized()}, snap);
  }
  lab.release();
}

TEST(GunGrab, TheAimPointDraggedAcrossTheSkyAimsTheGunThere) {
  GunnerLab lab;
  AppState s = gunnerAt(30, 25, cameraFrom(60, 35));
  aimByHand(lab, s, kSkyRadius, 75, 50);
  EXPECT_NEAR(s.section<GunnerState>().azimuthDeg, 75.0, 0.01);
  EXPECT_NEAR(s.section<GunnerState>().elevationDeg, 50.0, 0.01);
}

TEST(GunGrab, TheBarrelTakenHalfWayTurnsTheGunTheSame) {
  GunnerLab lab;
  AppState s = gunnerAt(30, 25, cameraFrom(10, 30));
  aimByHand(lab, s, 0.6 * scene::kGunMuzzle, -10, 40);
  EXPECT_NEAR(s.section<GunnerState>().azimuthDeg, -10.0, 0.01);
  EXPECT_NEAR(s.section<GunnerState>().elevationDeg, 40.0, 0.01);
}

TEST(GunGrab, AcrossTheZenithASmallMoveOfTheAimSwingsTheRingHalfATurn) {
  GunnerLab lab;
  AppState s = gunnerAt(30, 88, cameraFrom(120, 70));
  // The aim moves 4° over the top of the sky; the ring turns 180° (and the slider with it,
  // not round the other way to −150°).
  aimByHand(lab, s, kSkyRadius, 210, 88, false, 8);
  EXPECT_NEAR(std::acos(sight(30, 88).dot(sight(210, 88))), deg2rad(4.0), 1e-9);
  EXPECT_NEAR(s.section<GunnerState>().azimuthDeg, 210.0, 0.05);
  EXPECT_NEAR(s.section<GunnerState>().elevationDeg, 88.0, 0.01);
}

TEST(GunGrab, ShiftSnapsBothAnglesToFiveDegrees) {
  GunnerLab lab;
  AppState s = gunnerAt(30, 25, cameraFrom(60, 35));
  aimByHand(lab, s, kSkyRadius, 61.3, 47.2, true);
  EXPECT_DOUBLE_EQ(s.section<GunnerState>().azimuthDeg, 60.0);
  EXPECT_DOUBLE_EQ(s.section<GunnerState>().elevationDeg, 45.0);
}

TEST(GunGrab, AMissTakesNothingAndAPassKeepsItsDrags) {
  GunnerLab lab;
  AppState s = gunnerAt(30, 25);
  const scene::Camera camera = lab.cameraFor(s, 16.0f / 9);
  // The sky on the other side of the dome, far from the aim point: the drag orbits.
  EXPECT_FALSE(lab.grab(s, rayTo(camera, kSkyRadius, 150, 40)));
  EXPECT_FALSE(
      lineOfSightUnder(mountOf(s.section<GunnerState>()), rayTo(camera, kSkyRadius, 150, 40)));
  // A try-to-aim pass running: its drags aim at the ring's rate limits (step()), so the
  // aim point is not taken.
  lab.toggleExercise(s);
  lab.setPlaying(s, true);
  ASSERT_TRUE(lab.exercise.running());
  const GunnerState& g = s.section<GunnerState>();
  EXPECT_FALSE(
      lab.grab(s, rayTo(lab.cameraFor(s, 16.0f / 9), kSkyRadius, g.azimuthDeg, g.elevationDeg)));
}

TEST(GunGrab, HoverLightsTheGunAndTheAimMark) {
  GunnerLab lab;
  const AppState s = gunnerAt(30, 25);
  const scene::Camera camera = lab.cameraFor(s, 16.0f / 9);
  const auto aimMarkWidth = [&] {
    for (const scene::LineBatch& b : lab.view(s)->scene(camera).lines) {
      if (b.tag == kTagAimMark) return b.widthPx;
    }
    return 0.0f;
  };
  const float plain = aimMarkWidth();
  EXPECT_TRUE(lab.hover(s, rayTo(camera, kSkyRadius, 30, 25)));
  EXPECT_FALSE(lab.hover(s, rayTo(camera, kSkyRadius, 30, 25)));  // no change
  EXPECT_GT(aimMarkWidth(), plain);
  int lit = 0;
  for (const scene::MeshInstance& mesh : lab.view(s)->scene(camera).meshes) {
    lit += mesh.material.emissive > 0.3f && mesh.material.emissive < 1.0f;  // not the marker
  }
  EXPECT_EQ(lit, 1);
  EXPECT_TRUE(lab.hover(s, std::nullopt));
  EXPECT_EQ(aimMarkWidth(), plain);
}

TEST(GunGrab, TheAimStaysOnItsSideOfTheSkyUntilDraggedOverTheEdge) {
  // Seen from behind the gun (the camera at azimuth 210°), the aim at azimuth 30° is on the
  // far side of the sky sphere, and the ray through it crosses the near side too.
  GunnerLab lab;
  AppState s = gunnerAt(30, 25, cameraFrom(210, 20));
  const scene::Camera camera = *s.camera;
  const GunnerState& g = s.section<GunnerState>();
  const auto aimedAt = [&](const Eigen::Vector3d& d) {
    return sight(g.azimuthDeg, g.elevationDeg).dot(d.normalized()) > std::cos(deg2rad(0.01));
  };
  ASSERT_TRUE(lab.grab(s, rayTo(camera, kSkyRadius, 30, 25)));
  // Over the sphere: the far side's point under the pointer.
  const Eigen::Vector3d farPoint = sight(10, 40);
  lab.drag(s, rayTo(camera, kSkyRadius, 10, 40), false);
  EXPECT_TRUE(aimedAt(farPoint)) << g.azimuthDeg << "°, " << g.elevationDeg << "°";
  // Off the sphere, high above it: toward the ray's nearest approach, square to the ray;
  // back over the sphere, the near side.
  const Eigen::Vector3f above = kMountPosition + Eigen::Vector3f(0, 0, 60);
  const Ray off{camera.eye, (above - camera.eye).normalized()};
  lab.drag(s, off, false);
  EXPECT_NEAR(sight(g.azimuthDeg, g.elevationDeg).dot(off.direction.cast<double>()), 0.0, 1e-6);
  const Eigen::Vector3d nearPoint = sight(200, 50);
  ASSERT_GT(nearPoint.dot((camera.eye - kMountPosition).cast<double>()), 0.0);
  lab.drag(s, rayTo(camera, kSkyRadius, 200, 50), false);
  EXPECT_TRUE(aimedAt(nearPoint)) << g.azimuthDeg << "°, " << g.elevationDeg << "°";
  lab.release();
}

TEST(GunGrab, APointerOffTheSphereAimsAtItsOutline) {
  // A ray passing 2 m beside a 1 m sphere: the sphere's point nearest it, along its miss.
  const Eigen::Vector3f eye = kMountPosition + Eigen::Vector3f(-10, 2, 0);
  const Eigen::Vector3d d = skyDirection(eye, {1, 0, 0}, {1, 0, 0}, 1.0);
  EXPECT_LT((d.normalized() - Eigen::Vector3d(0, 1, 0)).norm(), 1e-6);
  const Eigen::Vector3d held = SphereHold(1.0, {eye, {1, 0, 0}}, {1, 0, 0}).taken();
  EXPECT_LT((held.normalized() - Eigen::Vector3d(0, 1, 0)).norm(), 1e-6);
}

}  // namespace
}  // namespace gimbal::labs::gunner
