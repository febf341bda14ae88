// The try-to-aim model of the gunner lab (docs/math.md §2): the target's path, the ring
// rate it needs, and where a rate-limited gunner loses it.
#include "labs/gunner/aim_exercise.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/euler.hpp"
#include "core/mount.hpp"
#include "labs/gunner/gunner_state.hpp"

namespace gimbal::labs::gunner {
namespace {

double azimuthDeg(const Eigen::Vector3d& d) { return rad2deg(std::atan2(d.y(), d.x())); }

TEST(AimExercise, RequiredAzimuthRateIsTheDerivativeOfTheTargetsAzimuth) {
  AimExercise x;
  for (double t : {1.0, 5.0, 7.5, 8.0, 9.0, 14.0}) {
    const double h = 1e-5;
    const double numeric = rad2deg(wrapAngle(deg2rad(azimuthDeg(x.targetDirection(t + h)) -
                                                     azimuthDeg(x.targetDirection(t - h))))) /
                           (2 * h);
    EXPECT_NEAR(x.requiredAzimuthRate(t), numeric, 1e-4 * std::max(1.0, std::abs(numeric))) << t;
  }
  // Halfway the pass is at its highest, 85° by default.
  EXPECT_NEAR(rad2deg(std::asin(x.targetDirection(8.0).z())), 85.0, 1e-9);
}

TEST(AimExercise, PerfectAimAtSixtyDegreesPerSecondLosesTheTargetNearTheZenith) {
  AimExercise x;  // 60°/s ring, 85° pass
  GunnerState s;
  x.start(s);
  const AimCommand follow{true, 0, 0, 0, 0};
  while (x.running()) {
    AimCommand c = follow;
    c.azimuthDeg = s.target.azimuthDeg;
    c.elevationDeg = s.target.elevationDeg;
    x.step(1.0 / 60.0, c, s);
  }
  ASSERT_TRUE(x.everLost());
  // Lost high up, where tan²e makes the ring too slow, not low in the sky.
  EXPECT_GT(x.firstLostElevationDeg(), 70.0);
  EXPECT_LT(x.firstLostElevationDeg(), 90.0);
  EXPECT_GT(x.peakRequiredRate(), 60.0);
  // The ring never exceeded its limit.
  EXPECT_LE(std::abs(x.ringRateDegPerS()), 60.0 + 1e-9);
}

TEST(AimExercise, ALowPassCanBeTrackedAndAPassOverheadNeedsAnUnboundedRate) {
  AimExercise low;
  low.settings.passElevationDeg = 40.0;
  GunnerState s;
  low.start(s);
  while (low.running()) {
    low.step(1.0 / 60.0, {true, 0, 0, s.target.azimuthDeg, s.target.elevationDeg}, s);
  }
  EXPECT_FALSE(low.everLost()) << low.firstLostElevationDeg();

  AimExercise overhead;
  overhead.settings.passElevationDeg = 90.0;
  overhead.start(s);
  while (overhead.running()) overhead.step(0.1, {}, s);
  EXPECT_TRUE(std::isinf(overhead.peakRequiredRate()));
  // The azimuth jumps by 180° across the zenith.
  EXPECT_NEAR(std::abs(azimuthDeg(overhead.targetDirection(7.9)) -
                       azimuthDeg(overhead.targetDirection(8.1))),
              180.0, 1e-6);
}

double elevationDeg(const Eigen::Vector3d& d) { return rad2deg(std::asin(d.normalized().z())); }

// The default pass in closed form (altitude 1): from 15° above one horizon to 15° above
// the other in 16 s, highest at 85°, so y = cot 85° and the half track L = √(cot²15° − y²).
struct DefaultPass {
  double y = 1.0 / std::tan(deg2rad(85.0));
  double L = std::sqrt(std::pow(1.0 / std::tan(deg2rad(15.0)), 2) - y * y);
  double v = 2.0 * L / 16.0;
};

TEST(AimExercise, RequiredRateIsVYTanSquaredE) {
  // The azimuth atan2(y, x) changes at v·y/(x² + y²), and along the path tan e = 1/√(x² + y²).
  const AimExercise x;
  const DefaultPass pass;
  EXPECT_NEAR(x.speed(), pass.v, 1e-12);
  EXPECT_NEAR(x.lateralOffset(), pass.y, 1e-12);
  for (double t : {0.5, 4.0, 7.0, 7.9, 8.0, 11.0}) {
    const double tanE = std::tan(deg2rad(elevationDeg(x.targetDirection(t))));
    EXPECT_NEAR(std::abs(x.requiredAzimuthRate(t)), rad2deg(pass.v * pass.y * tanE * tanE),
                1e-9 * rad2deg(pass.v / pass.y))
        << t;
  }
}

TEST(AimExercise, TheRateFirstExceedsTheLimitWhereVYTanSquaredEReachesIt) {
  const AimExercise x;  // 60°/s
  const DefaultPass pass;
  const double expected = rad2deg(std::atan(std::sqrt(deg2rad(60.0) / (pass.v * pass.y))));
  EXPECT_NEAR(x.overLimitElevationDeg(), expected, 1e-9);
  EXPECT_NEAR(x.overLimitElevationDeg(), 78.83, 0.01);
  // On the path itself: just below that elevation the rate is within the limit, just above
  // it is not (the path rises until t = 8 s).
  double lo = 0.0, hi = 8.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::abs(x.requiredAzimuthRate(mid)) > 60.0 ? hi : lo) = mid;
  }
  EXPECT_NEAR(elevationDeg(x.targetDirection(hi)), expected, 1e-6);

  AimExercise fast;
  fast.settings.ringRateLimitDegPerS = 360.0;  // above the peak v/y ≈ 305°/s
  EXPECT_TRUE(std::isnan(fast.overLimitElevationDeg()));
}

TEST(AimExercise, APerfectGunnerLosesTheTargetWhereItsLagReachesTheTolerance) {
  // Independently of the model's stepping: a gunner who turns the ring at the limit from
  // the moment the required rate exceeds it lags in azimuth by ∫(rate − limit) dt; with the
  // elevation on the target (it never needs more than v ≈ 27°/s), the aim is off by the
  // angle between (a − lag, e) and (a, e): cos off = sin²e + cos²e·cos lag.
  const AimExercise x;
  const double limit = deg2rad(60.0);
  double lag = 0.0, lostAt = std::nan("");
  const double dt = 1e-5;
  for (double t = 0.0; t < 16.0; t += dt) {
    const double rate = deg2rad(std::abs(x.requiredAzimuthRate(t)));
    if (rate > limit || lag > 0.0) lag = std::max(0.0, lag + (rate - limit) * dt);
    const double e = deg2rad(elevationDeg(x.targetDirection(t)));
    const double off =
        std::acos(std::sin(e) * std::sin(e) + std::cos(e) * std::cos(e) * std::cos(lag));
    if (rad2deg(off) > 5.0) {
      lostAt = rad2deg(e);
      break;
    }
  }
  ASSERT_FALSE(std::isnan(lostAt));
  EXPECT_NEAR(x.perfectGunnerLossElevationDeg(), lostAt, 0.05);
  // The figure for the default pass, and later than where the rate first
  // exceeds the limit: the lag needs time to grow to 5° of sky.
  EXPECT_NEAR(lostAt, 84.7, 0.05);
  EXPECT_GT(lostAt, x.overLimitElevationDeg() + 5.0);
}

TEST(AimExercise, APassWaitsToBeStartedAndLosesNothingBeforehand) {
  AimExercise x;
  GunnerState s;
  x.setUp(s);
  EXPECT_TRUE(x.ready());
  EXPECT_FALSE(x.running());
  x.step(1.0, {}, s);
  EXPECT_EQ(x.time(), 0.0);
  x.play();
  EXPECT_TRUE(x.running());
  x.step(0.5, {}, s);
  EXPECT_EQ(x.time(), 0.5);
  x.pause();
  x.step(0.5, {}, s);
  EXPECT_EQ(x.time(), 0.5);
}

TEST(AimExercise, LostClearsBackOnTargetAndTheTimeLostAddsUp) {
  AimExercise x;
  x.settings.ringRateLimitDegPerS = 360.0;
  x.settings.elevationRateLimitDegPerS = 360.0;
  GunnerState s;
  x.start(s);
  const double dt = 0.01;
  double lostFor = 0.0;
  const auto step = [&](const AimCommand& c) {
    x.step(dt, c, s);
    if (x.lost()) lostFor += dt;
  };
  // Hold the gun still low in the sky until the target is well away...
  while (x.errorDeg() < 10.0) step({});
  EXPECT_TRUE(x.lost());
  const double firstLostAt = x.firstLostTime();
  // ...then swing back onto it.
  for (int i = 0; i < 50; ++i) step({true, 0, 0, s.target.azimuthDeg, s.target.elevationDeg});
  EXPECT_FALSE(x.lost());
  EXPECT_LT(x.errorDeg(), kOnTargetDeg);
  EXPECT_TRUE(x.everLost());
  EXPECT_EQ(x.firstLostTime(), firstLostAt);
  EXPECT_NEAR(x.lostSeconds(), lostFor, 1e-9);
  EXPECT_GT(x.lostSeconds(), 0.0);
}

TEST(AimExercise, AfterThePassTheTargetHasFlownOff) {
  AimExercise x;
  GunnerState s;
  x.start(s);
  while (x.running()) x.step(0.1, {}, s);
  EXPECT_TRUE(x.finished());
  EXPECT_FALSE(x.ready());
  EXPECT_FALSE(s.target.show);
}

TEST(AimExercise, TappedArrowsSlewAtAFractionAndHeldOnesAtTheLimit) {
  EXPECT_EQ(slewFraction(0.0), kFineRateFraction);
  EXPECT_EQ(slewFraction(kFineSeconds - 0.01), kFineRateFraction);
  EXPECT_EQ(slewFraction(kFineSeconds), 1.0);
  EXPECT_LT(kFineRateFraction * 60.0, 20.0);  // a tap moves the gun less than 20°/s
}

TEST(SideSlide, CrossesTheLineOfSightSidewaysAtItsSpeed) {
  const SideSlide slide;  // 10°/s
  for (double e : {25.0, 80.0}) {
    const double a = deg2rad(135.0), el = deg2rad(e);
    const GunnerMount gun{a, el};
    EXPECT_LT((slide.direction(a, el, 0.0) - gun.lineOfSight()).norm(), 1e-12);
    // Its angular speed on the sky, and square to the elevation direction ∂d/∂e.
    const double h = 1e-4;
    const Eigen::Vector3d step = slide.direction(a, el, h) - slide.direction(a, el, 0.0);
    EXPECT_NEAR(rad2deg(step.norm() / h), 10.0, 1e-6);
    EXPECT_NEAR(step.normalized().dot(gun.jacobian().col(1).normalized()), 0.0, 1e-6);
    // Following it takes 10°/s / cos e of ring: the azimuth's own rate.
    const double da =
        rad2deg(wrapAngle(std::atan2(slide.direction(a, el, h).y(), slide.direction(a, el, h).x()) -
                          a)) /
        h;
    EXPECT_NEAR(std::abs(da), 10.0 / std::cos(el), 1e-3 * 10.0 / std::cos(el)) << e;
  }
  // It slides to its amplitude and back through the line of sight.
  EXPECT_NEAR(slide.offsetDeg(slide.amplitudeDeg / 10.0), slide.amplitudeDeg, 1e-12);
  EXPECT_NEAR(slide.offsetDeg(2 * slide.amplitudeDeg / 10.0), 0.0, 1e-12);
}

}  // namespace
}  // namespace gimbal::labs::gunner
