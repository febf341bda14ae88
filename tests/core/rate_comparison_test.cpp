// The rate-kinematics comparison (docs/math.md §4): exact step, quaternion RK4, Euler-rate
// RK4 and axis–angle RK4 from the same start.
#include "core/rate_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <optional>

#include "core/kinematics.hpp"

namespace gimbal {
namespace {

Eigen::Vector3d degrees(double a, double b, double c) {
  return Eigen::Vector3d(deg2rad(a), deg2rad(b), deg2rad(c));
}

RateComparison settings(const Eigen::Vector3d& omegaDeg, const Eigen::Vector3d& startDeg,
                        double h) {
  RateComparison s;
  s.omega = degrees(omegaDeg[0], omegaDeg[1], omegaDeg[2]);
  s.startAngles = degrees(startDeg[0], startDeg[1], startDeg[2]);
  s.step = h;
  return s;
}

std::vector<RateSample> run(const RateComparison& s, long steps) {
  RateStepper stepper(s);
  std::vector<RateSample> samples{stepper.sample()};
  for (long n = 0; n < steps; ++n) {
    stepper.step();
    samples.push_back(stepper.sample());
  }
  return samples;
}

bool sameBits(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 4) == 0;
}
bool sameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;
}

void expectSameBits(const RateSample& a, const RateSample& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_TRUE(sameBits(a.reference.toVector(), b.reference.toVector()));
  EXPECT_TRUE(sameBits(a.rk4.toVector(), b.rk4.toVector()));
  EXPECT_TRUE(sameBits(a.eulerIntegrated, b.eulerIntegrated));
  EXPECT_TRUE(sameBits(a.referenceEuler.angles, b.referenceEuler.angles));
  EXPECT_EQ(std::memcmp(&a.errEulerDeg, &b.errEulerDeg, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.errRk4Deg, &b.errRk4Deg, sizeof(double)), 0);
  EXPECT_EQ(a.eulerFailedAt, b.eulerFailedAt);
}

TEST(RateComparison, LessonTableOfAlphaRates) {
  // §4: r = 1 rad/s, γ = 45°: α̇ = 0.71, 40.5, 405 and 4050 rad/s, to the digits printed
  // there; exactly cos 45°/cos β (the last is 4051.42).
  const std::array<AlphaRateRow, 4> table = lessonAlphaRateTable();
  const double lesson[] = {0.71, 40.5, 405, 4050};
  const double rounding[] = {0.005, 0.05, 0.5, 5};
  const double betas[] = {0.0, 89.0, 89.9, 89.99};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(table[i].betaDeg, betas[i]);
    EXPECT_NEAR(table[i].alphaDot, lesson[i], rounding[i]) << betas[i];
    EXPECT_NEAR(table[i].alphaDot, std::cos(deg2rad(45)) / std::cos(deg2rad(betas[i])),
                1e-9 * table[i].alphaDot);
  }
}

TEST(RateComparison, ReferenceTurnsAtHalfTheBodyRate) {
  // q̇ = ½ q ⊗ (ω, 0) with |q| = 1, so |q̇| = |ω|/2: central differences of the samples.
  const RateComparison s = settings({10, 5, 3}, {30, 20, -40}, 0.01);
  const std::vector<RateSample> samples = run(s, 1000);
  for (size_t n = 1; n + 1 < samples.size(); ++n) {
    const Eigen::Vector4d qDot =
        (samples[n + 1].reference.toVector() - samples[n - 1].reference.toVector()) / (2 * s.step);
    ASSERT_NEAR(qDot.norm(), s.omega.norm() / 2, 1e-7) << n;
    // The exact step does not renormalise; rounding drifts the norm by ~1e-14 in 1000 steps.
    ASSERT_NEAR(samples[n].reference.norm(), 1.0, 1e-13) << n;
  }
}

TEST(RateComparison, ExactStepIsTheClosedFormTurnAboutAFixedAxis) {
  // From the identity with ω along a fixed axis, q(t) = exp(ωt/2) = (â sin(|ω|t/2), cos(|ω|t/2)).
  RateComparison s;
  s.omega = Eigen::Vector3d(0.3, -0.2, 0.6);  // rad/s, |ω| = 0.7
  s.step = 0.01;
  const Eigen::Vector3d axis = s.omega.normalized();
  for (const RateSample& x : run(s, 2000)) {
    const double half = s.omega.norm() * x.t / 2;
    const Eigen::Vector4d closed(axis[0] * std::sin(half), axis[1] * std::sin(half),
                                 axis[2] * std::sin(half), std::cos(half));
    ASSERT_LT((x.reference.toVector() - closed).norm(), 1e-13) << x.t;
  }
}

TEST(RateComparison, AllThreeAgreeFarFromLock) {
  const RateComparison s = settings({10, 5, 3}, {0, 20, 0}, 0.01);
  for (const RateSample& x : run(s, 1000)) {
    ASSERT_FALSE(x.eulerFailedAt);
    ASSERT_GT(distanceToLockDegrees(s.sequence, x.beta()), 10.0) << x.t;
    EXPECT_LT(x.errRk4Deg, 1e-9) << x.t;
    EXPECT_LT(x.errEulerDeg, 1e-9) << x.t;
    // The reference read back as angles is the Euler-integrated path (wrapped).
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(wrapAngle(x.eulerIntegrated[i] - x.referenceEuler.angles[i]), 0.0, 1e-10) << x.t;
    }
    ASSERT_TRUE(x.referenceRates);
    const EulerRates direct = eulerRates(s.sequence, x.referenceEuler.angles, s.omega);
    EXPECT_EQ(*x.referenceRates, direct.rates);
  }
}

TEST(RateComparison, EulerIntegrationBreaksDownPassingNearLockWhileRk4DoesNot) {
  // Pitching up from ZYX (0, 80°, 0) at 10°/s with a little roll and yaw: the reference
  // passes about 0.01° from β = 90° at t ≈ 1 s. Near the lock the Euler rates are stiff
  // (1/cos β), so a step of 0.1 s, which resolves the smooth path far from lock to 1e-6°,
  // leaves degrees of error behind after the pass.
  const RateComparison s = settings({0.01, 10, 0.01}, {0, 80, 0}, 0.1);
  const std::vector<RateSample> samples = run(s, 20);
  double closest = 90.0;
  for (const RateSample& x : samples) {
    closest = std::min(closest, distanceToLockDegrees(s.sequence, x.beta()));
    EXPECT_LT(x.errRk4Deg, 1e-8) << x.t;
    EXPECT_FALSE(x.eulerFailedAt) << x.t;
  }
  EXPECT_LT(closest, 1.0);
  EXPECT_LT(samples[9].errEulerDeg, 1e-5);  // t = 0.9 s, before the pass
  for (size_t n = 12; n < samples.size(); ++n) EXPECT_GT(samples[n].errEulerDeg, 1.0) << n;
}

TEST(RateComparison, EulerIntegrationThroughTheLockFailsAndKeepsItsLastAngles) {
  // Pure pitch from ZYX (0, 80°, 0) at 10°/s, h = 0.01 s: β reaches 90° at step 100, where
  // the last RK4 stage of step 99 → 100 lands on the lock.
  const RateComparison s = settings({0, 10, 0}, {0, 80, 0}, 0.01);
  const std::vector<RateSample> samples = run(s, 200);
  EXPECT_FALSE(samples[99].eulerFailedAt);
  const Eigen::Vector3d last = samples[99].eulerIntegrated;
  for (size_t n = 100; n < samples.size(); ++n) {
    const RateSample& x = samples[n];
    ASSERT_EQ(x.eulerFailedAt, 100) << n;
    EXPECT_EQ(x.eulerIntegrated, last) << n;
    EXPECT_TRUE(x.eulerIntegrated.allFinite());
    // Frozen at step 99 while the reference turns on about a fixed axis at 10°/s.
    EXPECT_NEAR(x.errEulerDeg, 10.0 * (x.t - 0.99), 1e-9) << n;
  }
  EXPECT_TRUE(samples[100].referenceAtLock());
  EXPECT_FALSE(samples[100].referenceRates);  // no rates at lock
  EXPECT_TRUE(samples[101].referenceRates);
}

TEST(RateComparison, DeterministicHoweverTheStepIsReached) {
  const RateComparison s = settings({25, -40, 60}, {10, 85, -30}, 0.005);
  const RateSample direct = simulateRatesTo(s, 700);
  expectSameBits(direct, simulateRatesTo(s, 700));

  RateStepper scrub(s);
  scrub.advanceTo(900);
  scrub.advanceTo(300);  // back: from the start again
  scrub.advanceTo(700);
  expectSameBits(direct, scrub.sample());

  RateStepper checkpoint(s);
  checkpoint.advanceTo(500);
  RateStepper copy = checkpoint;
  copy.advanceTo(700);
  expectSameBits(direct, copy.sample());
  EXPECT_EQ(checkpoint.stepIndex(), 500);
}

TEST(RateComparison, TimeSliderPicksTheNearestStep) {
  const RateComparison s = settings({1, 2, 3}, {0, 0, 0}, 0.01);
  EXPECT_EQ(stepNearest(s, 0.0), 0);
  EXPECT_EQ(stepNearest(s, -1.0), 0);
  EXPECT_EQ(stepNearest(s, 1.0), 100);
  EXPECT_EQ(stepNearest(s, 0.0149), 1);
  EXPECT_EQ(stepNearest(s, 0.0151), 2);
  EXPECT_DOUBLE_EQ(simulateRatesTo(s, stepNearest(s, 2.5)).t, 2.5);
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// The fourth integration, RK4 on the axis–angle rates: exact to RK4's order away from φ = 0,
// stopped where the path passes the identity (the axis undefined), where the quaternion
// RK4 goes on unharmed; and a start at the identity cannot begin.
TEST(RateComparisonAxisAngle, FailsWhereThePathPassesTheIdentity) {
  RateComparison through;
  through.sequence = *EulerSequence::parse("ZYX");
  through.startAngles = Eigen::Vector3d(deg2rad(30), 0, 0);
  through.omega = Eigen::Vector3d(0, 0, deg2rad(-30));  // back to the identity at t = 1 s
  through.step = 0.01;
  const RateSample passed = simulateRatesTo(through, 200);
  ASSERT_TRUE(passed.axisAngleFailedAt.has_value());
  EXPECT_NEAR(static_cast<double>(*passed.axisAngleFailedAt), 100.0, 1.0);
  EXPECT_LT(passed.errRk4Deg, 1e-9);
  EXPECT_GT(passed.errAxisAngleDeg, 25.0);  // it kept the attitude it had near φ = 0

  RateComparison atRest = through;
  atRest.startAngles = Eigen::Vector3d::Zero();
  EXPECT_EQ(simulateRatesTo(atRest, 1).axisAngleFailedAt, std::optional<long>(1));

  RateComparison away;
  away.sequence = *EulerSequence::parse("ZYX");
  away.startAngles = Eigen::Vector3d(deg2rad(30), deg2rad(20), deg2rad(10));
  away.omega = Eigen::Vector3d(deg2rad(5), deg2rad(10), deg2rad(-3));
  away.step = 0.01;
  const RateSample fine = simulateRatesTo(away, 200);
  EXPECT_FALSE(fine.axisAngleFailedAt.has_value());
  EXPECT_LT(fine.errAxisAngleDeg, 1e-6);
}

}  // namespace
}  // namespace gimbal
