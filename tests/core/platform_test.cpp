// core/platform: both gimbal chains reproduce the vehicle's attitude (the cluster stays
// fixed), the rates are the tracked angles' derivatives, the 1/cos growth of the three-gimbal
// rates, its lock on a pure pitch through 90°, and the four-gimbal inner roll held near its
// null by a fast servo on every path and not by a slow one.
#include "core/platform.hpp"

#include <gtest/gtest.h>

#include <random>

#include "core/kinematics.hpp"
#include "test_util.hpp"

namespace gimbal {
namespace {

Eigen::Matrix3d fourGimbalChain(const Eigen::Vector4d& a) {
  // Outer roll, pitch, inner roll, azimuth: R = Rz(az)·Rx(ir)·Ry(p)·Rx(or).
  return axisRotation(2, a[3]) * axisRotation(0, a[2]) * axisRotation(1, a[1]) *
         axisRotation(0, a[0]);
}

// Every sample of a path, with the servo limit given.
std::vector<PlatformSample> run(const PlatformSettings& settings, double duration) {
  PlatformSimulation sim(settings);
  std::vector<PlatformSample> samples{sim.sample()};
  while (sim.sample().t < duration - 1e-9) {
    sim.step();
    samples.push_back(sim.sample());
  }
  return samples;
}

double largestInnerRoll(const std::vector<PlatformSample>& samples) {
  double largest = 0.0;
  for (const PlatformSample& s : samples) largest = std::max(largest, std::abs(s.four[2]));
  return largest;
}

TEST(Platform, NearestAnglesGiveTheMatrixAndStayNearThePrevious) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Matrix3d R = test::randomRotation(rng).toRotationMatrix();
    const Eigen::Vector3d previous(angle(rng) * 3, angle(rng), angle(rng) * 3);
    for (const EulerSequence& seq : {kThreeGimbalOrder, kFourGimbalInner}) {
      const Eigen::Vector3d a = nearestAngles(seq, R, previous);
      EXPECT_LT(test::maxAbsDiff(eulerToMatrix(seq, a), R), 1e-12) << n;
      for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(a[i] - previous[i]), kPi + 1e-12) << n;
    }
  }
  // At lock only α − γ is fixed; the change is shared, and the matrix is still R.
  const Eigen::Vector3d previous(0.3, 1.5, 0.1);
  const Eigen::Matrix3d locked = eulerToMatrix(kThreeGimbalOrder, {0.5, kPi / 2, 0.0});
  const Eigen::Vector3d a = nearestAngles(kThreeGimbalOrder, locked, previous);
  EXPECT_LT(test::maxAbsDiff(eulerToMatrix(kThreeGimbalOrder, a), locked), 1e-12);
  EXPECT_NEAR(a[0] - previous[0], previous[2] - a[2], 1e-12);
}

TEST(Platform, BothGimbalChainsReproduceTheVehicleOnEveryPath) {
  // The gimbal angles turn the cluster back from the vehicle: it stays fixed.
  for (const VehiclePath& path : vehiclePaths()) {
    for (const PlatformSample& s : run(path.settings, path.duration)) {
      const Eigen::Matrix3d R = s.q.toActive();
      ASSERT_LT(test::maxAbsDiff(eulerToMatrix(kThreeGimbalOrder, s.three), R), 1e-9)
          << path.name << " t = " << s.t;
      ASSERT_LT(test::maxAbsDiff(fourGimbalChain(s.four), R), 1e-9) << path.name << " t = " << s.t;
    }
  }
}

TEST(Platform, TheRatesAreTheDerivativesOfTheTrackedAngles) {
  for (const VehiclePath& path : vehiclePaths()) {
    const std::vector<PlatformSample> samples = run(path.settings, path.duration);
    const double h = path.settings.step;
    for (std::size_t i = 1; i + 1 < samples.size(); i += 7) {
      const PlatformSample& s = samples[i];
      if (s.threeRates && s.middle < deg2rad(75.0)) {
        const Eigen::Vector3d d = (samples[i + 1].three - samples[i - 1].three) / (2 * h);
        EXPECT_LT((d - *s.threeRates).norm(), 5e-3 * std::max(1.0, d.norm()))
            << path.name << " t = " << s.t;
      }
      if (!s.fourRates || !samples[i - 1].fourRates || !samples[i + 1].fourRates) continue;
      // The outer roll moves by its command over the step.
      EXPECT_NEAR((samples[i + 1].four[0] - s.four[0]) / h, (*s.fourRates)[0], 1e-12);
      // The others by their rates, where the command is steady (it jumps when the servo
      // saturates, and the other rates with it).
      const double before = (*samples[i - 1].fourRates)[0], after = (*samples[i + 1].fourRates)[0];
      if (std::abs(after - before) > 1e-3) continue;
      const Eigen::Vector3d d =
          (samples[i + 1].four.tail<3>() - samples[i - 1].four.tail<3>()) / (2 * h);
      EXPECT_LT((d - s.fourRates->tail<3>()).cwiseAbs().maxCoeff(),
                5e-3 * std::max(1.0, s.fourRates->cwiseAbs().maxCoeff()))
          << path.name << " t = " << s.t;
    }
  }
}

TEST(Platform, TheThreeGimbalRatesGrowAsOneOverCosOfTheMiddleAngle) {
  // A vehicle yawing at r with the middle gimbal at β needs the inner and outer gimbals to
  // turn at r/cos β: ×2.92 at 70°, ×11.47 at 85°.
  for (double betaDeg : {0.0, 70.0, 85.0, 89.0}) {
    PlatformSettings s = constantRates({0.0, 0.0, 0.1});
    s.start = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitY(), deg2rad(betaDeg));
    const PlatformSample x = PlatformSimulation(s).sample();
    ASSERT_TRUE(x.threeRates);
    EXPECT_NEAR(std::abs((*x.threeRates)[0]), 0.1 / std::cos(deg2rad(betaDeg)), 1e-12) << betaDeg;
  }
  EXPECT_NEAR(1 / std::cos(deg2rad(70.0)), 2.92, 0.005);
  EXPECT_NEAR(1 / std::cos(deg2rad(85.0)), 11.47, 0.005);
}

TEST(Platform, APurePitchThroughNinetyLocksTheThreeGimbalsButNotTheFour) {
  // Nose up at 10°/s from level: the middle angle is 10t, at 90° at t = 9 s.
  const std::vector<PlatformSample> samples =
      run(constantRates(Eigen::Vector3d(0, -10, 0) * deg2rad(1.0)), 12.0);
  for (const PlatformSample& s : samples) {
    if (s.t <= 9.0) {
      EXPECT_NEAR(rad2deg(s.middle), 10 * s.t, 1e-9) << s.t;
    }
  }
  const PlatformSample& lock = samples[900];
  EXPECT_DOUBLE_EQ(lock.t, 9.0);
  EXPECT_TRUE(lock.threeLocked);
  EXPECT_FALSE(lock.threeRates.has_value());
  // The middle gimbal's own rate still exists there: it follows the pitch at 10°/s.
  EXPECT_NEAR(std::abs(rad2deg(lock.threeMiddleRate)), 10.0, 1e-9);
  EXPECT_NEAR(lock.threeMiddleRate, (*samples[899].threeRates)[1], 1e-9);
  EXPECT_TRUE(lock.fourRates.has_value());  // the four gimbals still have three square axes
  EXPECT_FALSE(samples[899].threeLocked);
  // What the three cannot follow: a turn about the cluster's x, across the middle (y) axis
  // and the aligned outer and inner axes (both along z now).
  const Eigen::Vector3d lost = lostAxis(lock.three);
  EXPECT_NEAR(std::abs(lost.x()), 1.0, 1e-9);
  const Eigen::Matrix3d axes = gimbalAxes(kThreeGimbalOrder, lock.three).axes;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(lost.dot(axes.col(i)), 0.0, 1e-9);
}

TEST(Platform, AFastServoHoldsTheInnerRollNearItsNullOnEveryPath) {
  // At 360°/s the inner roll stays within 10° on every path (0.9°, 0.7° and 7.0° here).
  for (const VehiclePath& path : vehiclePaths()) {
    PlatformSettings s = path.settings;
    s.servoLimit = deg2rad(360.0);
    EXPECT_LT(rad2deg(largestInnerRoll(run(s, path.duration))), 10.0) << path.name;
  }
}

TEST(Platform, ASlowServoLetsTheInnerRollWanderFromItsNull) {
  // The barrel roll turns the vehicle about its nose, the outer roll's own axis, at 30°/s: an
  // outer roll limited to 5°/s leaves the rest to the inner roll.
  const VehiclePath& barrel = vehiclePaths()[1];
  PlatformSettings s = barrel.settings;
  s.servoLimit = deg2rad(60.0);
  EXPECT_LT(rad2deg(largestInnerRoll(run(s, barrel.duration))), 5.0);
  s.servoLimit = deg2rad(5.0);
  EXPECT_GT(rad2deg(largestInnerRoll(run(s, barrel.duration))), 15.0);
}

TEST(Platform, ThePitchOverPassesTheVertical1Point7DegreesAway) {
  // A constant body rate turns the nose about a fixed axis n; from level with ω = (0, q, r), n
  // is asin(r/|ω|) out of the horizontal, and so is the nose's closest pass to the vertical.
  const std::vector<PlatformSample> pitch = run(vehiclePaths()[0].settings, 18.0);
  double highest = 0.0;
  for (const PlatformSample& s : pitch) highest = std::max(highest, s.middle);
  EXPECT_NEAR(rad2deg(highest), 90.0 - rad2deg(std::asin(0.3 / std::hypot(10.0, 0.3))), 0.01);
  EXPECT_GT(rad2deg(highest), kCoarseAlignDeg);
}

}  // namespace
}  // namespace gimbal
