// Quaternion attitude control and its Lyapunov function (docs/math.md §5).
#include "core/attitude.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "test_util.hpp"

namespace gimbal {
namespace {

RigidBody lessonBody() {
  RigidBody body;
  body.inertia = Eigen::Vector3d(1, 2, 3).asDiagonal();
  return body;
}

AttitudeController lessonController(bool useSignEta) {
  AttitudeController c;
  c.Kd = 2.0 * Eigen::Matrix3d::Identity();
  c.k = 1.0;
  c.useSignEta = useSignEta;
  return c;
}

AttitudeState tumbling() {
  AttitudeState s;
  s.q = EulerParams::fromAxisAngle(Eigen::Vector3d(1, -2, 0.5), deg2rad(200));
  s.omega = Eigen::Vector3d(0.8, -0.4, 1.1);
  return s;
}

// The signed turn about z, ∫ω_z dt (trapezoidal), and its largest magnitude on the way.
double peakTurnAboutZ(const SimulationResult& r) {
  double turned = 0.0, peak = 0.0;
  for (size_t n = 1; n < r.samples.size(); ++n) {
    const double h = r.samples[n].t - r.samples[n - 1].t;
    turned += 0.5 * h * (r.samples[n].state.omega.z() + r.samples[n - 1].state.omega.z());
    if (std::abs(turned) > std::abs(peak)) peak = turned;
  }
  return peak;
}

TEST(AttitudeController, TorqueIsTheControlLaw) {
  AttitudeController c = lessonController(false);
  c.desired = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitX(), 0.3);
  const AttitudeState s = tumbling();
  const EulerParams qe = errorQuaternion(s.q, c.desired);
  ASSERT_LT(qe.eta, 0.0);
  EXPECT_LT((c.torque(s) - (-c.Kd * s.omega - c.k * qe.eps)).norm(), 1e-15);
  c.useSignEta = true;
  EXPECT_LT((c.torque(s) - (-c.Kd * s.omega + c.k * qe.eps)).norm(), 1e-15);
}

TEST(AttitudePlant, TorqueFreeMotionKeepsEnergyAndWorldMomentum) {
  const RigidBody body = lessonBody();
  AttitudeController off;
  off.Kd.setZero();
  off.k = 0.0;
  AttitudeState s = tumbling();
  const auto energy = [&](const AttitudeState& x) {
    return 0.5 * x.omega.dot(body.inertia * x.omega);
  };
  const auto momentum = [&](const AttitudeState& x) {
    return Eigen::Vector3d(x.q.toActive() * body.inertia * x.omega);
  };
  const double e0 = energy(s);
  const Eigen::Vector3d h0 = momentum(s);
  for (int n = 0; n < 1000; ++n) s = stepAttitude(body, off, s, 0.01);
  EXPECT_NEAR(energy(s), e0, 1e-8);
  EXPECT_LT((momentum(s) - h0).norm(), 1e-8);
  EXPECT_NEAR(s.q.norm(), 1.0, 1e-15);
}

TEST(Lyapunov, RateFormulaMatchesFiniteDifference) {
  const RigidBody body = lessonBody();
  for (bool sign : {false, true}) {
    AttitudeController c = lessonController(sign);
    c.Kd << 2.0, 0.3, 0.0, 0.3, 1.5, -0.2, 0.0, -0.2, 1.0;  // symmetric positive definite
    c.desired = EulerParams::fromAxisAngle(Eigen::Vector3d(0, 1, 1), 0.4);
    const AttitudeState s = tumbling();
    const double h = 1e-4;
    const double fd = (lyapunov(body, c, stepAttitude(body, c, s, h)) -
                       lyapunov(body, c, stepAttitude(body, c, s, -h))) /
                      (2 * h);
    EXPECT_NEAR(lyapunovRate(c, s), fd, 1e-7) << sign;
    EXPECT_LT(lyapunovRate(c, s), 0.0);
  }
}

TEST(Lyapunov, NeverIncreasesAlongARun) {
  const RigidBody body = lessonBody();
  for (bool sign : {false, true}) {
    const AttitudeController c = lessonController(sign);
    const SimulationResult r = simulateAttitude(body, c, tumbling(), 0.01, 40.0);
    ASSERT_EQ(r.samples.size(), 4001u);
    EXPECT_EQ(r.samples.front().t, 0.0);
    EXPECT_NEAR(r.samples.back().t, 40.0, 1e-12);
    for (size_t n = 1; n < r.samples.size(); ++n)
      ASSERT_LE(r.samples[n].V, r.samples[n - 1].V + 1e-12) << "t = " << r.samples[n].t;
    EXPECT_LT(r.samples.back().V, 1e-6 * r.samples.front().V);
    EXPECT_LT(r.samples.back().state.omega.norm(), 1e-3);
  }
}

// §5: I = diag(1, 2, 3), k = 1, K_d = 2·1, start 350° about z at rest, desired identity.
// Measured with h = 0.01 s (h = 0.1 s and 0.001 s agree to 0.002°):
//   plain law: swings through 351.47° (1.47° overshoot past the target), then settles back;
//              ∫|ω|dt is 351.36° after 30 s and 352.97° once settled (60 s).
//   sign(η_e): swings through 10.12°; ∫|ω|dt is 10.24° once settled.
// So "about 351°" is the swing (or a 30 s run); the settled ∫|ω|dt is nearer 353°.
TEST(AttitudeExample, PlainLawUnwindsSignLawTakesTheShortWay) {
  const RigidBody body = lessonBody();
  AttitudeState start;
  start.q = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitZ(), deg2rad(350));
  ASSERT_NEAR(errorQuaternion(start.q, EulerParams::identity()).eta, -0.996, 5e-4);

  const SimulationResult plain = simulateAttitude(body, lessonController(false), start, 0.01, 60);
  EXPECT_NEAR(rad2deg(std::abs(peakTurnAboutZ(plain))), 351.0, 0.5);
  EXPECT_NEAR(rad2deg(plain.angleTurned), 353.0, 0.1);
  const SimulationResult plain30 = simulateAttitude(body, lessonController(false), start, 0.01, 30);
  EXPECT_NEAR(rad2deg(plain30.angleTurned), 351.0, 0.5);
  EXPECT_NEAR(errorQuaternion(plain.samples.back().state.q, EulerParams::identity()).eta, 1.0,
              1e-9);

  const SimulationResult shortWay = simulateAttitude(body, lessonController(true), start, 0.01, 60);
  EXPECT_NEAR(rad2deg(std::abs(peakTurnAboutZ(shortWay))), 10.0, 0.2);
  EXPECT_NEAR(rad2deg(shortWay.angleTurned), 10.0, 0.3);
  // It ends at η_e = −1: the same attitude as η_e = +1.
  EXPECT_NEAR(errorQuaternion(shortWay.samples.back().state.q, EulerParams::identity()).eta, -1.0,
              1e-9);
}

// The settled figures of §5's example through the sample stream: 40 s is long enough for
// both laws to end within 0.1° of the target (plain 0.044°, sign(η_e) 0.00002°; after 30 s
// the plain law is still 1.4° away).
TEST(AttitudeExample, BothLawsSettleWithinATenthOfADegree) {
  const RigidBody body = lessonBody();
  AttitudeState start;
  start.q = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitZ(), deg2rad(350));
  for (bool sign : {false, true}) {
    const SimulationResult r = simulateAttitude(body, lessonController(sign), start, 0.01, 40);
    const SimulationSample& last = r.samples.back();
    EXPECT_NEAR(last.t, 40.0, 1e-12);
    if (sign) {
      EXPECT_LT(rad2deg(last.angleTurned), 15.0);
    } else {
      EXPECT_GT(rad2deg(last.angleTurned), 340.0);
    }
    EXPECT_EQ(last.angleTurned, r.angleTurned);
    EXPECT_LT(rad2deg(last.qe.toAxisAngle().angle), 0.1) << sign;
  }
}

// Random starts, both laws, a full symmetric K_d: V never rises by more than rounding, and
// the simulation's own record of the largest rise agrees.
TEST(Lyapunov, NonIncreasingAlongRandomRuns) {
  std::mt19937_64 rng(51);
  std::normal_distribution<double> n(0.0, 1.0);
  RigidBody body;
  body.inertia << 2.0, 0.1, -0.2, 0.1, 3.0, 0.3, -0.2, 0.3, 4.0;
  for (int trial = 0; trial < 8; ++trial) {
    AttitudeController c = lessonController(trial % 2 == 1);
    c.Kd << 1.5, 0.2, 0.0, 0.2, 1.0, 0.1, 0.0, 0.1, 2.0;
    c.k = 0.5 + trial * 0.25;
    c.desired = EulerParams::fromEigen(test::randomRotation(rng));
    AttitudeState s;
    s.q = EulerParams::fromEigen(test::randomRotation(rng));
    s.omega = Eigen::Vector3d(n(rng), n(rng), n(rng));
    const SimulationResult r = simulateAttitude(body, c, s, 0.01, 20.0);
    double rise = 0.0;
    for (size_t i = 1; i < r.samples.size(); ++i) {
      rise = std::max(rise, r.samples[i].V - r.samples[i - 1].V);
    }
    EXPECT_LT(rise, 1e-12) << trial;
    EXPECT_EQ(r.maxLyapunovIncrease, rise) << trial;
  }
}

TEST(Lyapunov, SampledRateMatchesFiniteDifferenceOfSampledV) {
  const RigidBody body = lessonBody();
  AttitudeController c = lessonController(false);
  c.desired = EulerParams::fromAxisAngle(Eigen::Vector3d(1, 0, 1), 0.5);
  // The central difference is off by V'''·h²/6, about 5e-8 here.
  const double h = 1e-4;
  const SimulationResult r = simulateAttitude(body, c, tumbling(), h, 2.0);
  for (size_t i = 1; i + 1 < r.samples.size(); i += 500) {
    const double fd = (r.samples[i + 1].V - r.samples[i - 1].V) / (2 * h);
    const SimulationSample& x = r.samples[i];
    EXPECT_NEAR(x.Vdot, fd, 2e-7) << x.t;
    EXPECT_EQ(x.Vdot, -x.state.omega.dot(c.Kd * x.state.omega));
  }
}

TEST(AttitudeSimulation, SamplesHoldTheLawTheErrorAndTheAngleTurnedSoFar) {
  const RigidBody body = lessonBody();
  AttitudeController c = lessonController(true);
  c.desired = EulerParams::fromAxisAngle(Eigen::Vector3d(0, 1, 0), 2.0);
  const double h = 0.01;
  const SimulationResult r = simulateAttitude(body, c, tumbling(), h, 3.0);
  AttitudeSimulation sim(body, c, tumbling(), h);
  double turned = 0.0;
  for (size_t i = 0; i < r.samples.size(); ++i) {
    const SimulationSample& x = r.samples[i];
    if (i > 0) {
      sim.step();
      const Eigen::Vector3d w0 = r.samples[i - 1].state.omega, w1 = x.state.omega;
      turned += 0.5 * h * (w0.norm() + w1.norm());
    }
    EXPECT_EQ(sim.stepIndex(), static_cast<long>(i));
    EXPECT_EQ(sim.sample().state.q.toVector(), x.state.q.toVector());
    EXPECT_EQ(x.qe.toVector(), errorQuaternion(x.state.q, c.desired).toVector());
    EXPECT_EQ(x.torque, c.torque(x.state));
    EXPECT_EQ(x.V, lyapunov(body, c, x.state));
    EXPECT_NEAR(x.angleTurned, turned, 1e-12);
  }
}

TEST(AttitudePlant, TorqueFreeSamplesKeepEnergyAndWorldMomentum) {
  RigidBody body;
  body.inertia << 2.0, 0.1, -0.2, 0.1, 3.0, 0.3, -0.2, 0.3, 4.0;
  AttitudeController off;
  off.Kd.setZero();
  off.k = 0.0;
  const SimulationResult r = simulateAttitude(body, off, tumbling(), 0.01, 20.0);
  const AttitudeState& s0 = r.samples.front().state;
  const double energy = 0.5 * s0.omega.dot(body.inertia * s0.omega);
  const Eigen::Vector3d momentum = s0.q.toActive() * body.inertia * s0.omega;
  for (const SimulationSample& x : r.samples) {
    // With k = 0 and K_d = 0, V is the kinetic energy and nothing drains it.
    ASSERT_NEAR(x.V, energy, 1e-9) << x.t;
    ASSERT_LT((x.state.q.toActive() * body.inertia * x.state.omega - momentum).norm(), 1e-9) << x.t;
    ASSERT_EQ(x.torque, Eigen::Vector3d::Zero());
    ASSERT_EQ(x.Vdot, 0.0);
  }
  EXPECT_GT(r.angleTurned, 1.0);  // it did tumble
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

// dV/dt term by term: each term from its own formula, for both laws at random states; the
// gyroscopic term vanishes, the potential's rate is k·s·ωᵀε_e, u's stiffness part cancels
// it, the sum is −ωᵀK_dω, and a finite difference of V along the motion agrees.
TEST(LyapunovTerms, TheStiffnessCancelsLeavingTheDamping) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RigidBody body;
  body.inertia = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  for (const bool signEta : {false, true}) {
    AttitudeController c;
    c.k = 1.5;
    c.Kd = Eigen::Vector3d(2.0, 0.5, 1.0).asDiagonal();
    c.useSignEta = signEta;
    c.desired = EulerParams::fromAxisAngle(Eigen::Vector3d(0.2, 1, 0.3), 0.7);
    for (int i = 0; i < 50; ++i) {
      AttitudeState s;
      s.q = EulerParams::fromAxisAngle(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)),
                                       3.0 * unit(rng));
      s.omega = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      const LyapunovTerms t = lyapunovTerms(body, c, s);
      const EulerParams qe = errorQuaternion(s.q, c.desired);
      const double target = targetEta(c, qe);
      EXPECT_EQ(t.target, signEta ? (qe.eta < 0 ? -1.0 : 1.0) : 1.0);
      EXPECT_EQ(t.target, target);
      EXPECT_NEAR(t.gyroscopic, 0.0, 1e-14);
      EXPECT_NEAR(t.potentialRate, c.k * target * s.omega.dot(qe.eps), 1e-13);
      EXPECT_NEAR(t.powerOfU, t.damping + t.stiffnessWork, 1e-13);
      EXPECT_NEAR(t.potentialRate + t.stiffnessWork, 0.0, 1e-13);
      EXPECT_NEAR(t.total(), lyapunovRate(c, s), 1e-12);
      // Along the motion, V changes at that rate (RK4 steps of 1e-5 s each way; unless the
      // sign law's target flips between them).
      const double h = 1e-5;
      const AttitudeState ahead = stepAttitude(body, c, s, h);
      const AttitudeState behind = stepAttitude(body, c, s, -h);
      if (targetEta(c, errorQuaternion(ahead.q, c.desired)) != target ||
          targetEta(c, errorQuaternion(behind.q, c.desired)) != target) {
        continue;
      }
      const double difference = (lyapunov(body, c, ahead) - lyapunov(body, c, behind)) / (2 * h);
      EXPECT_NEAR(difference, t.total(), 1e-7);
    }
  }
}

}  // namespace
}  // namespace gimbal
