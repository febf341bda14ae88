// core/interpolation against peers and closed forms: Eigen's slerp and angular distance, the
// paths' own finite differences, nlerp's speed 2 sin Ω / |p|², and the lengths of the paths.
#include "core/interpolation.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_util.hpp"

namespace gimbal {
namespace {

constexpr Interpolation kMethods[] = {Interpolation::EulerLinear, Interpolation::Slerp,
                                      Interpolation::Nlerp};

InterpolationEnds ends(const char* sequence, const Eigen::Vector3d& fromDeg,
                       const Eigen::Vector3d& toDeg, bool shortWay = true) {
  return {*EulerSequence::parse(sequence), fromDeg * deg2rad(1.0), toDeg * deg2rad(1.0), shortWay};
}

// Random ends in a random one of the 24 sequences, angles within ±180°.
InterpolationEnds randomEnds(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  std::uniform_int_distribution<std::size_t> pick(0, EulerSequence::allNames().size() - 1);
  InterpolationEnds e;
  e.sequence = *EulerSequence::parse(EulerSequence::allNames()[pick(rng)]);
  e.from = {angle(rng), angle(rng), angle(rng)};
  e.to = {angle(rng), angle(rng), angle(rng)};
  return e;
}

// The path's speed by a central difference of its attitudes: the angle turned between s − h
// and s + h, over 2h.
double differencedSpeed(Interpolation method, const InterpolationEnds& e, double s, double h) {
  const Turn turn = turnBetween(interpolate(method, e, s - h), interpolate(method, e, s + h));
  return std::min(turn.angle, 2 * kPi - turn.angle) / (2 * h);
}

double eigenAngle(const EulerParams& a, const EulerParams& b) {
  return a.toEigen().angularDistance(b.toEigen());
}

TEST(Interpolation, TheShortSlerpIsEigensSlerpAndTheCoresSlerp) {
  std::mt19937_64 rng(11);
  for (int n = 0; n < 200; ++n) {
    const InterpolationEnds e = randomEnds(rng);
    const QuaternionEnds q = quaternionEnds(e);
    for (double s : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
      const Eigen::Quaterniond peer = q.a.toEigen().slerp(s, q.b.toEigen());
      const EulerParams ours = interpolate(Interpolation::Slerp, e, s);
      EXPECT_LT(eigenAngle(ours, EulerParams::fromEigen(peer)), 1e-12) << n << " s = " << s;
      EXPECT_LT(eigenAngle(ours, slerp(q.a, q.b, s)), 1e-12) << n << " s = " << s;
    }
  }
}

TEST(Interpolation, EveryPathRunsFromAToB) {
  std::mt19937_64 rng(12);
  for (int n = 0; n < 100; ++n) {
    const InterpolationEnds e = randomEnds(rng);
    const EulerParams a = fromEuler(e.sequence, e.from), b = fromEuler(e.sequence, e.to);
    for (Interpolation m : kMethods) {
      EXPECT_LT(eigenAngle(interpolate(m, e, 0.0), a), 1e-12);
      EXPECT_LT(eigenAngle(interpolate(m, e, 1.0), b), 1e-7);  // acos near 1: half the digits
    }
  }
}

TEST(Interpolation, SlerpTurnsAtAConstantRateEqualToTheAngleOfAInverseB) {
  std::mt19937_64 rng(13);
  for (int n = 0; n < 100; ++n) {
    const InterpolationEnds e = randomEnds(rng);
    const QuaternionEnds q = quaternionEnds(e);
    const double angle = eigenAngle(q.a, q.b);  // the peer's angle of A⁻¹B
    if (angle < 1e-3) continue;
    double lowest = INFINITY, highest = 0.0;
    for (int i = 1; i < 1000; ++i) {
      const double w = differencedSpeed(Interpolation::Slerp, e, i / 1000.0, 1e-4);
      lowest = std::min(lowest, w);
      highest = std::max(highest, w);
    }
    EXPECT_LT(highest - lowest, 1e-9 * angle) << n;
    EXPECT_NEAR(highest, angle, 1e-9) << n;
    EXPECT_NEAR(angularSpeed(Interpolation::Slerp, e, 0.3).value(), angle, 1e-12) << n;
    EXPECT_NEAR(pathLength(Interpolation::Slerp, e).value(), angle, 1e-12) << n;
  }
}

TEST(Interpolation, EachSpeedIsTheDerivativeOfItsPath) {
  std::mt19937_64 rng(14);
  for (int n = 0; n < 200; ++n) {
    const InterpolationEnds e = randomEnds(rng);
    for (Interpolation m : kMethods) {
      for (double s : {0.05, 0.3, 0.5, 0.81, 0.95}) {
        const double w = angularSpeed(m, e, s).value();
        EXPECT_NEAR(differencedSpeed(m, e, s, 1e-5), w, 1e-6 * std::max(1.0, w))
            << e.sequence.name() << " method " << static_cast<int>(m) << " s = " << s;
      }
    }
  }
}

TEST(Interpolation, NlerpsSpeedIsTwoSinOmegaOverThePathsSquaredLength) {
  // p(s) = (1 − s)q_A + s·q_B with q_A·q_B = cos Ω: the quaternion turns at sin Ω/|p|², so the
  // body at 2 sin Ω/|p|²: 2 sin Ω at the ends, 4 tan(Ω/2) in the middle.
  const InterpolationEnds e = ends("ZYX", {10, 20, 30}, {100, -30, 60});
  const QuaternionEnds q = quaternionEnds(e);
  const double omega = std::acos(q.a.toVector().dot(q.b.toVector()));
  for (double s : {0.0, 0.2, 0.5, 0.7, 1.0}) {
    const double p2 = ((1 - s) * q.a.toVector() + s * q.b.toVector()).squaredNorm();
    EXPECT_NEAR(angularSpeed(Interpolation::Nlerp, e, s).value(), 2 * std::sin(omega) / p2, 1e-12)
        << s;
  }
  EXPECT_NEAR(angularSpeed(Interpolation::Nlerp, e, 0.5).value(), 4 * std::tan(omega / 2), 1e-12);
}

TEST(Interpolation, NlerpFollowsSlerpsArcSoItsLengthIsTheSame) {
  std::mt19937_64 rng(15);
  for (int n = 0; n < 100; ++n) {
    const InterpolationEnds e = randomEnds(rng);
    const QuaternionEnds q = quaternionEnds(e);
    const double angle = eigenAngle(q.a, q.b);
    for (double s : {0.2, 0.5, 0.8}) {
      const EulerParams x = interpolate(Interpolation::Nlerp, e, s);
      // On the shortest arc from A to B: the two legs add up to the whole.
      EXPECT_NEAR(eigenAngle(q.a, x) + eigenAngle(x, q.b), angle, 1e-7) << n;
    }
    EXPECT_NEAR(pathLength(Interpolation::Nlerp, e).value(), angle, 1e-7 * std::max(1.0, angle))
        << n;
  }
}

TEST(Interpolation, TheEulerPathIsLongerAndNearLockFarLonger) {
  // Far from lock a little longer than the shortest turn.
  const InterpolationEnds regular = ends("ZYX", {10, 20, 30}, {60, -10, 45});
  EXPECT_GT(pathLength(Interpolation::EulerLinear, regular).value(),
            pathLength(Interpolation::Slerp, regular).value() + 1e-3);
  // Near β = 90°, α and γ turn about nearly opposite axes and only α − γ moves the body much:
  // Z-Y-X (0°, 85°, 0°) and (170°, 85°, −170°) are 22° apart, but mixing the angles runs
  // α − γ through 340°, nearly a whole turn about the vertical.
  const InterpolationEnds nearLock = ends("ZYX", {0, 85, 0}, {170, 85, -170});
  const double shortest = pathLength(Interpolation::Slerp, nearLock).value();
  EXPECT_LT(rad2deg(shortest), 25.0);
  EXPECT_GT(pathLength(Interpolation::EulerLinear, nearLock).value(), 10 * shortest);
  std::mt19937_64 rng(16);
  for (int n = 0; n < 200; ++n) {
    const InterpolationEnds e = randomEnds(rng);
    EXPECT_GE(pathLength(Interpolation::EulerLinear, e).value(),
              pathLength(Interpolation::Slerp, e).value() - 1e-9)
        << n;
  }
}

TEST(Interpolation, WithoutTheFlipSlerpTakesTheLongWayRound) {
  // α from 170° to −170° about z: q_A·q_B < 0. Flipped, slerp turns the 20°; not, the 340°.
  InterpolationEnds e = ends("ZYX", {170, 0, 0}, {-170, 0, 0});
  EXPECT_TRUE(quaternionEnds(e).flipped);
  EXPECT_NEAR(rad2deg(pathLength(Interpolation::Slerp, e).value()), 20.0, 1e-9);
  e.shortWay = false;
  EXPECT_FALSE(quaternionEnds(e).flipped);
  EXPECT_NEAR(rad2deg(pathLength(Interpolation::Slerp, e).value()), 340.0, 1e-9);
  // Half way it is at α = 0, the far side: 170° from both ends.
  const EulerParams half = interpolate(Interpolation::Slerp, e, 0.5);
  EXPECT_NEAR(rad2deg(angleBetween(half, quaternionEnds(e).a)), 170.0, 1e-9);
  EXPECT_NEAR(rad2deg(angleBetween(half, EulerParams::identity())), 0.0, 1e-9);
  // The Euler angles go the long way too: α through 0.
  EXPECT_NEAR(rad2deg(pathLength(Interpolation::EulerLinear, e).value()), 340.0, 1e-9);
}

TEST(Interpolation, TheTurnBetweenIsTheAngleOfTheGivenQuaternions) {
  const EulerParams a = EulerParams::fromAxisAngle({1, 2, 3}, 0.4);
  const EulerParams b = a * EulerParams::fromAxisAngle({0, 1, 0}, 1.2);
  Turn t = turnBetween(a, b);
  EXPECT_NEAR(t.angle, 1.2, 1e-12);
  EXPECT_TRUE(t.axis.isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  t = turnBetween(a, {-b.eps, -b.eta});  // the same attitude, the other way round
  EXPECT_NEAR(t.angle, 2 * kPi - 1.2, 1e-12);
  EXPECT_NEAR(turnBetween(a, a).angle, 0.0, 1e-15);
}

// Issue 20: from an attitude to itself the long way, q_B = −q_A and nlerp's straight line
// passes through the zero quaternion at s = ½. There it is undefined (none, not 1e18); on
// either side the attitude stands still, so the length up to the pass is 0.
TEST(Nlerp, IsUndefinedWhereItsLinePassesThroughZeroAndRightEverywhereElse) {
  InterpolationEnds e = ends("ZYX", {0, 0, 0}, {360, 0, 0});
  e.shortWay = false;
  EXPECT_FALSE(isDefined(Interpolation::Nlerp, e, 0.5));
  EXPECT_FALSE(angularSpeed(Interpolation::Nlerp, e, 0.5).has_value());
  EXPECT_FALSE(pathLength(Interpolation::Nlerp, e).has_value());
  EXPECT_TRUE(isDefined(Interpolation::Slerp, e, 0.5));
  EXPECT_NEAR(angleBetween(interpolate(Interpolation::Nlerp, e, 0.5), EulerParams::identity()), 0.0,
              1e-12);
  EXPECT_NEAR(angularSpeed(Interpolation::Nlerp, e, 0.25).value(), 0.0, 1e-9);
  EXPECT_NEAR(pathLength(Interpolation::Nlerp, e, 0.0, 0.4).value(), 0.0, 1e-9);
  EXPECT_NEAR(rad2deg(pathLength(Interpolation::Slerp, e).value()), 360.0, 1e-9);

  // One degree short of it, nlerp is defined everywhere and turns the same 359° as slerp,
  // though almost all of it near s = ½ (Simpson's rule on 1024 intervals missed it).
  e = ends("ZYX", {0, 0, 0}, {359, 0, 0});
  e.shortWay = false;
  EXPECT_TRUE(isDefined(Interpolation::Nlerp, e, 0.5));
  EXPECT_NEAR(rad2deg(pathLength(Interpolation::Nlerp, e).value()), 359.0, 1e-9);
  EXPECT_NEAR(rad2deg(pathLength(Interpolation::Nlerp, e, 0.0, 0.5).value() +
                      pathLength(Interpolation::Nlerp, e, 0.5, 1.0).value()),
              359.0, 1e-9);
}

}  // namespace
}  // namespace gimbal
