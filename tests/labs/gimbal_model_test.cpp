// The gimbal lab's model: the composition the panel shows, the second solution, the
// distance to lock and Apollo's lamps, and intrinsic ↔ extrinsic.
#include "labs/gimbal/gimbal_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "labs/gimbal/gimbal_state.hpp"

namespace gimbal::labs::gimbal_lab {
namespace {

GimbalState randomState(const std::string& sequence, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  GimbalState s;
  s.sequence = *EulerSequence::parse(sequence);
  s.alphaDeg = angle(rng);
  s.betaDeg = angle(rng);
  s.gammaDeg = angle(rng);
  return s;
}

TEST(GimbalModel, TheProductOfTheElementalTurnsIsTheEpsilonOfTheMatrixForAll24Sequences) {
  std::mt19937 rng(7);
  for (const std::string& name : EulerSequence::allNames()) {
    for (int i = 0; i < 200; ++i) {
      const GimbalModel m = modelOf(randomState(name, rng));
      // The panel's ε (active R): the robust extraction of R.
      const Eigen::Vector4d panel = m.extraction.params.toVector();
      EXPECT_LT((m.product.toVector() - panel).norm(), 1e-12) << name;
      // Each factor turns about its ring's axis, by that ring's angle.
      for (std::size_t k = 0; k < 3; ++k) {
        const EulerParams::AxisAngle aa = m.factors[k].toAxisAngle();
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(m.nested.axes[k]);
        EXPECT_NEAR(std::abs(aa.axis.dot(axis)), 1.0, 1e-12) << name;
      }
      // Independent peer: Eigen's AngleAxis product in the same nested order.
      Eigen::Quaterniond peer = Eigen::Quaterniond::Identity();
      for (std::size_t k = 0; k < 3; ++k) {
        peer =
            peer * Eigen::Quaterniond(Eigen::AngleAxisd(m.nestedAngles[static_cast<int>(k)],
                                                        Eigen::Vector3d::Unit(m.nested.axes[k])));
      }
      EXPECT_TRUE(peer.toRotationMatrix().isApprox(m.R, 1e-12)) << name;
    }
  }
}

TEST(GimbalModel, TheSecondSolutionGivesTheSameMatrixAndIsMissingAtLock) {
  std::mt19937 rng(11);
  for (const std::string& name : EulerSequence::allNames()) {
    for (int i = 0; i < 100; ++i) {
      const GimbalModel m = modelOf(randomState(name, rng));
      ASSERT_TRUE(m.solution.second.has_value()) << name;
      EXPECT_TRUE(eulerToMatrix(m.sequence, *m.solution.second).isApprox(m.R, 1e-12)) << name;
    }
  }
  GimbalState lock;
  lock.alphaDeg = 40;
  lock.betaDeg = 90;
  lock.gammaDeg = 15;
  EXPECT_FALSE(modelOf(lock).solution.second.has_value());
}

TEST(GimbalModel, TheDistanceToLockIsExactForTheAngleAsTyped) {
  const EulerSequence zyx = *EulerSequence::parse("ZYX"), zxz = *EulerSequence::parse("ZXZ");
  EXPECT_EQ(lockDistanceDeg(zyx, 70.0), 20.0);
  EXPECT_EQ(lockDistanceDeg(zyx, -70.0), 20.0);
  EXPECT_EQ(lockDistanceDeg(zyx, 110.0), 20.0);
  EXPECT_EQ(lockDistanceDeg(zyx, 85.0), 5.0);
  EXPECT_EQ(lockDistanceDeg(zyx, 90.0), 0.0);
  EXPECT_EQ(lockDistanceDeg(zyx, 89.99), 90.0 - 89.99);  // exactly the double's distance
  // Proper Euler: from 0° or 180°.
  EXPECT_EQ(lockDistanceDeg(zxz, 20.0), 20.0);
  EXPECT_EQ(lockDistanceDeg(zxz, 160.0), 20.0);
  EXPECT_EQ(lockDistanceDeg(zxz, -5.0), 5.0);
  // The same as the core's distance from radians, to rounding.
  for (double b : {-123.4, -89.0, 0.5, 45.0, 89.99, 179.0}) {
    for (const EulerSequence& seq : {zyx, zxz}) {
      EXPECT_NEAR(lockDistanceDeg(seq, b), distanceToLockDegrees(seq, deg2rad(b)), 1e-12) << b;
    }
  }
}

TEST(GimbalModel, ApolloLampsLightOnlyStrictlyPastTheirThresholds) {
  // docs/math.md §6: the GIMBAL LOCK lamp past 70° (20° from lock), coarse align past 85°.
  EXPECT_EQ(apolloLamp(20.0), ApolloLamp::Dark);  // exactly 70°: not past
  EXPECT_EQ(apolloLamp(std::nextafter(20.0, 0.0)), ApolloLamp::GimbalLock);
  EXPECT_EQ(apolloLamp(5.0), ApolloLamp::GimbalLock);  // exactly 85°
  EXPECT_EQ(apolloLamp(std::nextafter(5.0, 0.0)), ApolloLamp::CoarseAlign);
  EXPECT_EQ(apolloLamp(0.0), ApolloLamp::CoarseAlign);
}

TEST(GimbalModel, SwitchingIntrinsicAndExtrinsicKeepsTheRotation) {
  std::mt19937 rng(11);
  for (const std::string& name : EulerSequence::allNames()) {
    GimbalState s = randomState(name, rng);
    const Eigen::Matrix3d before = modelOf(s).R;
    switchKind(s.sequence, s.alphaDeg, s.gammaDeg);
    EXPECT_NE(s.sequence.intrinsic, EulerSequence::parse(name)->intrinsic);
    EXPECT_LT((modelOf(s).R - before).cwiseAbs().maxCoeff(), 1e-12) << name;
    switchKind(s.sequence, s.alphaDeg, s.gammaDeg);
    EXPECT_EQ(s.sequence.name(), name);
  }
  GimbalState zyx;
  switchKind(zyx.sequence, zyx.alphaDeg, zyx.gammaDeg);
  EXPECT_EQ(zyx.sequence.name(), "xyz");  // docs/math.md: ZYX (α, β, γ) is xyz (γ, β, α)
}

TEST(GimbalModel, AtLockTheFixedEntriesAreTheFirstColumnAndTheLastRow) {
  GimbalState s;
  s.alphaDeg = 40.0;
  s.betaDeg = 90.0;
  s.gammaDeg = 15.0;
  Eigen::Matrix<bool, 3, 3> expected;
  expected << true, false, false, true, false, false, true, true, true;  // docs/math.md §1
  EXPECT_EQ(modelOf(s).fixedByLock, expected);
}

}  // namespace
}  // namespace gimbal::labs::gimbal_lab
