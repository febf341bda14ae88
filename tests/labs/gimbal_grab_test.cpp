// Rings you can grab: the ray under the pointer finds the ring, and a drag turns that ring
// about its own axle by the angle the pointer went round it; Shift snaps to 5°; near lock
// the outer and the inner ring turn the body about the same line.
#include "labs/gimbal/gimbal_grab.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gimbal/gimbal_model.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "scene/euler_gimbal.hpp"

namespace gimbal::labs::gimbal_lab {
namespace {

AppState gimbalAt(const std::string& sequence, double a, double b, double c) {
  AppState s;
  s.lab = "gimbal";
  GimbalState& g = s.section<GimbalState>();
  g.sequence = *EulerSequence::parse(sequence);
  g.alphaDeg = a;
  g.betaDeg = b;
  g.gammaDeg = c;
  return s;
}

// The ray from the lab's camera through a world point.
Ray rayTo(const GimbalLab& lab, const AppState& s, const Eigen::Vector3d& point) {
  const scene::Camera camera = lab.cameraFor(s, 16.0f / 9);
  return {camera.eye, (point.cast<float>() - camera.eye).normalized()};
}

// The point of ring `ring` at `degrees` round its circle.
Eigen::Vector3d ringPoint(const GimbalModel& m, int ring, double degrees) {
  const scene::RingPlacement p = scene::ringPlacement(m, ring);
  const double a = deg2rad(degrees);
  return scene::kGimbalCenter.cast<double>() +
         p.radius * (std::cos(a) * p.orientation.col(0) + std::sin(a) * p.orientation.col(1));
}

// A point of the ring that the pointer finds (nothing in front of it there), away from the
// axle's ends; as degrees round the ring.
std::optional<double> visibleOn(const GimbalLab& lab, const AppState& s, int ring) {
  const GimbalModel m = modelOf(s.section<GimbalState>());
  for (double d = 0; d < 360; d += 5) {
    // Off the axle's ends too (the pins), where the ring's points barely move as it turns.
    const Eigen::Vector3d p = ringPoint(m, ring, d);
    const Eigen::Vector3d axle = m.axes.axes.col(ring);
    const Eigen::Vector3d fromAxle = p - scene::kGimbalCenter.cast<double>();
    if ((fromAxle - fromAxle.dot(axle) * axle).norm() <
        0.5 * scene::ringPlacement(m, ring).radius) {
      continue;
    }
    // The pointer takes that very point: nothing of this ring or another in front of it.
    const std::optional<RingHit> hit = ringUnder(m, rayTo(lab, s, p));
    if (hit && hit->ring == ring && (hit->point - p).norm() < 2e-3) return d;
  }
  return std::nullopt;
}

// Takes `ring` where the pointer finds it and drags the pointer to where that point would be
// after `degrees` about the ring's axle.
void turnRing(GimbalLab& lab, AppState& s, int ring, double degrees, bool snap = false) {
  const GimbalModel m = modelOf(s.section<GimbalState>());
  const std::optional<double> at = visibleOn(lab, s, ring);
  ASSERT_TRUE(at) << "ring " << ring;
  const Eigen::Vector3d from = ringPoint(m, ring, *at);
  ASSERT_TRUE(lab.grab(s, rayTo(lab, s, from))) << "ring " << ring;
  const Eigen::Vector3d c = scene::kGimbalCenter.cast<double>();
  const Eigen::Vector3d axle = m.axes.axes.col(ring);
  // Two moves, as a pointer makes them: half way, then all the way.
  for (const double part : {0.5, 1.0}) {
    const Eigen::Vector3d to = c + Eigen::AngleAxisd(deg2rad(part * degrees), axle) * (from - c);
    lab.drag(s, rayTo(lab, s, to), snap);
  }
  lab.release();
}

TEST(GimbalGrab, EachRingTurnsItsOwnAngleByHowFarThePointerWentRound) {
  for (const std::string& seq : {std::string("ZYX"), std::string("xyz"), std::string("ZXZ")}) {
    for (int ring = 0; ring < 3; ++ring) {
      GimbalLab lab;
      AppState s = gimbalAt(seq, 35, 25, -20);
      const GimbalModel before = modelOf(s.section<GimbalState>());
      const Eigen::Vector3d anglesBefore = anglesDeg(s.section<GimbalState>());
      turnRing(lab, s, ring, 30.0);
      const Eigen::Vector3d change = anglesDeg(s.section<GimbalState>()) - anglesBefore;
      const int written = before.writtenIndex[static_cast<std::size_t>(ring)];
      for (int i = 0; i < 3; ++i) {
        // To the float rays' precision.
        EXPECT_NEAR(change[i], i == written ? 30.0 : 0.0, 0.05) << seq << " ring " << ring;
      }
    }
  }
}

TEST(GimbalGrab, ShiftSnapsToFiveDegreesAndAMissOrbits) {
  GimbalLab lab;
  AppState s = gimbalAt("ZYX", 35, 25, -20);
  turnRing(lab, s, 0, 32.3, true);
  EXPECT_DOUBLE_EQ(s.section<GimbalState>().alphaDeg, 65.0);  // 67.3° snapped
  // A ray at the sky, well above the gimbal, takes no ring: the window orbits instead.
  const GimbalModel m = modelOf(s.section<GimbalState>());
  EXPECT_FALSE(
      lab.grab(s, rayTo(lab, s, scene::kGimbalCenter.cast<double>() + Eigen::Vector3d(0, 0, 8))));
  EXPECT_FALSE(ringUnder(m, rayTo(lab, s, scene::kGimbalCenter.cast<double>())).has_value());
  // In the step-through the rings stand at the turns made: none is taken.
  s.section<GimbalState>().turns = 1.0;
  EXPECT_FALSE(lab.grab(s, rayTo(lab, s, ringPoint(m, 0, *visibleOn(lab, s, 0)))));
}

TEST(GimbalGrab, HoverLightsTheRingUnderThePointer) {
  GimbalLab lab;
  const AppState s = gimbalAt("ZYX", 35, 25, -20);
  const GimbalModel m = modelOf(s.section<GimbalState>());
  EXPECT_TRUE(lab.hover(s, rayTo(lab, s, ringPoint(m, 1, *visibleOn(lab, s, 1)))));
  EXPECT_FALSE(lab.hover(s, rayTo(lab, s, ringPoint(m, 1, *visibleOn(lab, s, 1)))));
  const scene::Scene lit = lab.view(s)->scene(lab.cameraFor(s, 16.0f / 9));
  int litRings = 0;
  for (const scene::MeshInstance& mesh : lit.meshes) litRings += mesh.material.emissive > 0.3f;
  EXPECT_EQ(litRings, 1);
  EXPECT_TRUE(lab.hover(s, std::nullopt));
}

// At β = 90° the outer and the inner ring turn the body about one line (a1 ∥ a3): the point
// of the lesson, felt by hand.
TEST(GimbalGrab, NearLockTheOuterAndInnerRingsTurnTheBodyAboutOneLine) {
  const auto turnAxisOf = [](int ring) {
    GimbalLab lab;
    AppState s = gimbalAt("ZYX", 40, 90, 15);
    const Eigen::Matrix3d before = modelOf(s.section<GimbalState>()).R;
    turnRing(lab, s, ring, 20.0);
    const Eigen::Matrix3d after = modelOf(s.section<GimbalState>()).R;
    return Eigen::AngleAxisd(after * before.transpose()).axis();
  };
  const Eigen::Vector3d outer = turnAxisOf(0), inner = turnAxisOf(2);
  EXPECT_NEAR(std::abs(outer.dot(inner)), 1.0, 1e-6);
  EXPECT_NEAR(std::abs(outer.z()), 1.0, 1e-6);  // both about the world's z
}

}  // namespace
}  // namespace gimbal::labs::gimbal_lab
