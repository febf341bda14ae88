#include "scene/models.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "mesh_checks.hpp"

namespace gimbal::scene {
namespace {

using testing::isWellFormed;

TEST(Models, AreBuiltOnceAndShared) {
  const Models& a = models();
  const Models& b = models();
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(a.biplane.get(), b.biplane.get());
}

TEST(Models, EveryMeshIsWellFormed) {
  const Models& m = models();
  for (const auto& mesh : {m.biplane, m.mountRing, m.gun, m.enemy, m.gimbalAircraft, m.marker}) {
    ASSERT_TRUE(mesh);
    EXPECT_TRUE(isWellFormed(*mesh));
  }
  for (const auto& ring : m.gimbalRings)
    for (const auto& mesh : ring) EXPECT_TRUE(isWellFormed(*mesh));
  for (const auto& pins : m.gimbalPins)
    for (const auto& mesh : pins) EXPECT_TRUE(isWellFormed(*mesh));
}

// The aircraft sits fixed in the inner ring and turns with it: it must fit inside the
// ring's tube in every attitude, i.e. inside the sphere of the ring's inner edge.
TEST(Models, GimbalAircraftFitsInsideTheInnerRing) {
  const float clearance = kGimbalRingRadius[2] - 0.07f;  // ring radius minus tube radius
  float reach = 0.0f;
  for (const Vertex& v : models().gimbalAircraft->vertices)
    reach = std::max(reach, v.position.norm());
  EXPECT_LT(reach, clearance);
  EXPECT_GT(reach, 0.8f * clearance);  // and is not lost in it
}

// The rings nest without touching: each ring's tube clears the next one in.
TEST(Models, GimbalRingsNestWithClearance) {
  for (std::size_t i = 0; i + 1 < kGimbalRingRadius.size(); ++i) {
    EXPECT_GT(kGimbalRingRadius[i] - kGimbalRingRadius[i + 1], 2 * 0.07f);
  }
}

TEST(Models, ColoursFollowTheAxisAndTheHighlightIsDistinct) {
  // X red, Y green, Z blue: the axis's own channel dominates.
  for (int axis = 0; axis < 3; ++axis) {
    const Color c = axisColor(axis);
    Eigen::Index strongest;
    c.maxCoeff(&strongest);
    EXPECT_EQ(strongest, axis);
    EXPECT_GT((c - kLockHighlight).norm(), 0.5f);
  }
}

TEST(Models, BiplaneIsWiderThanLongLikeAWw1TwoSeater) {
  // Bristol F.2b: span 11.96 m, length 7.87 m. The model's bounds must be in proportion.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e9f), hi = -lo;
  for (const Vertex& v : models().biplane->vertices) {
    lo = lo.cwiseMin(v.position);
    hi = hi.cwiseMax(v.position);
  }
  const Eigen::Vector3f size = hi - lo;
  EXPECT_NEAR(size.y(), 11.96f, 0.3f);
  EXPECT_NEAR(size.x(), 7.87f, 0.8f);
  EXPECT_LT(size.z(), 3.5f);
  // The gunner's pivot (the origin) is above the fuselage, within the length.
  EXPECT_GT(0.0f, lo.x());
  EXPECT_LT(0.0f, hi.x());
}

}  // namespace
}  // namespace gimbal::scene
