// Rate kinematics (docs/math.md §4).
#include "core/kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_util.hpp"

namespace gimbal {
namespace {

const EulerSequence kZYX = *EulerSequence::parse("ZYX");

TEST(QuaternionRate, MatchesFiniteDifferenceAndHamiltonForm) {
  std::mt19937_64 rng(21);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const EulerParams q = EulerParams::fromEigen(test::randomRotation(rng));
    const Eigen::Vector3d w(n(rng), n(rng), n(rng));
    const Eigen::Vector4d rate = quaternionRate(q, w);
    // ½ q ⊗ (ω, 0).
    const Eigen::Vector4d hamilton = 0.5 * (q * EulerParams{w, 0.0}).toVector();
    EXPECT_LT((rate - hamilton).norm(), 1e-15);
    // Body-frame ω: q(t) = q ⊗ exp(ωt/2).
    const double h = 1e-5;
    const Eigen::Vector4d fd =
        (integrateExact(q, w, h).toVector() - integrateExact(q, w, -h).toVector()) / (2 * h);
    EXPECT_LT((rate - fd).norm(), 1e-9);
    // Normality is preserved: d/dt |q|² = 2 qᵀq̇ = 0.
    EXPECT_NEAR(q.toVector().dot(rate), 0.0, 1e-15);
  }
}

TEST(EulerRates, ZyxMatchesTheClosedFormOfSection4) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 200; ++trial) {
    const double a = u(rng) * 2, b = u(rng), g = u(rng) * 2;
    const double p = u(rng), q = u(rng), r = u(rng);
    const EulerRates er = eulerRates(kZYX, {a, b, g}, {p, q, r});
    ASSERT_FALSE(er.singular);
    const double common = q * std::sin(g) + r * std::cos(g);
    EXPECT_NEAR(er.rates[0], common / std::cos(b), 1e-12);
    EXPECT_NEAR(er.rates[1], q * std::cos(g) - r * std::sin(g), 1e-12);
    EXPECT_NEAR(er.rates[2], p + common * std::tan(b), 1e-12);
  }
}

TEST(EulerRates, ZyxBlowsUpNearNinetyDegrees) {
  // §4: r = 1 rad/s and γ = 45° give α̇ = 0.71, 40.5, 405 and 4050 rad/s; the tolerances
  // are the rounding of those printed values (the exact last one is 4051.4).
  const Eigen::Vector3d omega(0, 0, 1);
  const struct {
    double betaDeg, alphaDot, rounding;
  } rows[] = {{0.0, 0.71, 0.005}, {89.0, 40.5, 0.05}, {89.9, 405, 0.5}, {89.99, 4050, 5}};
  for (const auto& row : rows) {
    const EulerRates er = eulerRates(kZYX, {0.3, deg2rad(row.betaDeg), deg2rad(45)}, omega);
    ASSERT_FALSE(er.singular) << row.betaDeg;
    EXPECT_NEAR(er.rates[0], row.alphaDot, row.rounding) << row.betaDeg;
  }
  const EulerRates locked = eulerRates(kZYX, {0.3, deg2rad(90), deg2rad(45)}, omega);
  EXPECT_TRUE(locked.singular);
  EXPECT_EQ(locked.rates, Eigen::Vector3d::Zero());
  EXPECT_TRUE(eulerRates(*EulerSequence::parse("ZXZ"), {0.3, 0.0, 0.2}, omega).singular);
}

// The rates are the time derivatives of the angles that matrixToEuler reads off the
// rotating body R(t) = R0·exp(t·[ω]×), for every sequence.
TEST(EulerRates, AllSequencesMatchFiniteDifferencesOfTheAngles) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const std::string& name : EulerSequence::allNames()) {
    const EulerSequence seq = *EulerSequence::parse(name);
    // Middle angles well away from lock, outer ones away from the ±π seam.
    const double middle = seq.isProperEuler() ? 1.2 + 0.5 * u(rng) : 0.8 * u(rng);
    const Eigen::Vector3d ang(2.0 * u(rng), middle, 2.0 * u(rng));
    const Eigen::Vector3d w(u(rng), u(rng), u(rng));
    const Eigen::Matrix3d R0 = eulerToMatrix(seq, ang);
    const double h = 1e-6;
    const auto anglesAt = [&](double t) {
      const Eigen::Matrix3d R =
          R0 * Eigen::AngleAxisd(w.norm() * t, w.normalized()).toRotationMatrix();
      return matrixToEuler(seq, R).angles;
    };
    const Eigen::Vector3d fd = (anglesAt(h) - anglesAt(-h)) / (2 * h);
    const EulerRates er = eulerRates(seq, ang, w);
    ASSERT_FALSE(er.singular) << name;
    EXPECT_LT((er.rates - fd).norm(), 1e-6) << name;
  }
}

TEST(Integration, ExactStepComposesAndRk4ConvergesAtFourthOrder) {
  const EulerParams q0 = EulerParams::fromAxisAngle(Eigen::Vector3d(1, 2, 3), 0.7);
  const Eigen::Vector3d w(0.4, -1.1, 2.3);
  const double T = 2.0;
  const EulerParams truth = q0 * EulerParams::fromAxisAngle(w, w.norm() * T);
  const auto run = [&](int steps, bool exact) {
    EulerParams q = q0;
    for (int n = 0; n < steps; ++n)
      q = exact ? integrateExact(q, w, T / steps) : integrateRK4(q, w, T / steps);
    return q;
  };
  EXPECT_LT((run(100, true).toVector() - truth.toVector()).norm(), 1e-13);
  EXPECT_EQ(integrateExact(q0, Eigen::Vector3d::Zero(), 0.1).toVector(), q0.toVector());
  // |ω| is taken scaled: a huge rate over a tiny step is the same turn, not inf·0.
  EXPECT_LT((integrateExact(q0, 1e200 * w, 1e-200 * T).toVector() - truth.toVector()).norm(),
            1e-15);
  const EulerParams coarse = run(20, false), fine = run(40, false);
  EXPECT_NEAR(coarse.norm(), 1.0, 1e-15);
  const double errCoarse = (coarse.toVector() - truth.toVector()).norm();
  const double errFine = (fine.toVector() - truth.toVector()).norm();
  EXPECT_GT(errCoarse, 1e-9);  // RK4 still drifts in angle
  EXPECT_NEAR(errCoarse / errFine, 16.0, 3.0);
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// The rate matrix: E maps the Euler rates back to the body rates for all 24 strings, its
// determinant is the gimbal axes' up to the written order's sign, and for Z-Y-X its inverse
// is the notes' α̇ = (q sγ + r cγ)/cβ, β̇ = q cγ − r sγ, γ̇ = p + (q sγ + r cγ) tan β.
TEST(RateMatrix, MapsTheEulerRatesBackToTheBodyRates) {
  const Eigen::Vector3d angles(deg2rad(35), deg2rad(50), deg2rad(-20));
  const Eigen::Vector3d omega(0.3, -0.8, 1.1);
  for (const std::string& name : EulerSequence::allNames()) {
    const EulerSequence seq = *EulerSequence::parse(name);
    const Eigen::Matrix3d E = rateMatrix(seq, angles);
    const EulerRates rates = eulerRates(seq, angles, omega);
    ASSERT_FALSE(rates.singular) << name;
    EXPECT_LT((E * rates.rates - omega).norm(), 1e-12) << name;
    EXPECT_NEAR(std::abs(E.determinant()), std::abs(gimbalAxes(seq, angles).det), 1e-12) << name;
  }
  const double b = deg2rad(50), g = deg2rad(-20);
  const double p = omega[0], q = omega[1], r = omega[2];
  const Eigen::Vector3d notes((q * std::sin(g) + r * std::cos(g)) / std::cos(b),
                              q * std::cos(g) - r * std::sin(g),
                              p + (q * std::sin(g) + r * std::cos(g)) * std::tan(b));
  const Eigen::Matrix3d E = rateMatrix(*EulerSequence::parse("ZYX"), angles);
  EXPECT_LT((E.inverse() * omega - notes).norm(), 1e-12);
  EXPECT_NEAR(E.determinant(), -std::cos(b), 1e-12);  // −cos β for Z-Y-X
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// The axis–angle rates are the exact motion's: q(t) = q0 ⊗ exp(ωt/2) read as axis and angle,
// differenced centrally; and they blow up as φ → 0 like |a×ω|/φ (cot(φ/2)/2 ≈ 1/φ), where the
// quaternion's rates stay |ω|/2.
TEST(AxisAngleRates, AreTheExactMotionsAndBlowUpAsPhiGoesToZero) {
  const Eigen::Vector3d omega(0.4, -0.3, 0.2);  // rad/s, body
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 2).normalized();
  for (const double phi : {1.0, 0.1, 0.01, 0.001}) {
    const EulerParams q0 = EulerParams::fromAxisAngle(axis, phi);
    const double h = 1e-4 * phi;
    const EulerParams::AxisAngle ahead = integrateExact(q0, omega, h).toAxisAngle();
    const EulerParams::AxisAngle behind = integrateExact(q0, omega, -h).toAxisAngle();
    const Eigen::Vector3d axisRate = (ahead.axis - behind.axis) / (2 * h);
    const AxisAngleRates rates = axisAngleRates(axis, phi, omega);
    ASSERT_FALSE(rates.singular);
    EXPECT_LT((rates.axisRate - axisRate).norm(), 1e-6 * rates.axisRate.norm()) << phi;
    EXPECT_NEAR(rates.angleRate, (ahead.angle - behind.angle) / (2 * h), 1e-7) << phi;
    if (phi <= 0.01) {
      EXPECT_NEAR(rates.axisRate.norm() * phi, axis.cross(omega).norm(), 1e-3) << phi;
    }
    EXPECT_NEAR(quaternionRate(q0, omega).norm(), omega.norm() / 2, 1e-15);
  }
  EXPECT_TRUE(axisAngleRates(axis, 0.0, omega).singular);
  EXPECT_TRUE(axisAngleRates(axis, 2 * kPi, omega).singular);
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// At lock only α̇ and γ̇ separately are lost: β̇ = q cγ − r sγ for Z-Y-X, at β = 90° too, and
// off lock it is the solved rate's middle component, for all 24 strings.
TEST(EulerRatesMiddle, ExistsAtLockToo) {
  const Eigen::Vector3d omega(0.3, -0.8, 1.1);
  const double g = deg2rad(-20);
  const EulerRates lock =
      eulerRates(*EulerSequence::parse("ZYX"), Eigen::Vector3d(deg2rad(35), kPi / 2, g), omega);
  EXPECT_TRUE(lock.singular);
  EXPECT_NEAR(lock.middle, omega[1] * std::cos(g) - omega[2] * std::sin(g), 1e-12);
  for (const std::string& name : EulerSequence::allNames()) {
    const Eigen::Vector3d angles(deg2rad(35), deg2rad(50), g);
    const EulerRates r = eulerRates(*EulerSequence::parse(name), angles, omega);
    ASSERT_FALSE(r.singular) << name;
    EXPECT_NEAR(r.middle, r.rates[1], 1e-12) << name;
  }
}

}  // namespace
}  // namespace gimbal
