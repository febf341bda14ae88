// Euler parameters: matrices, extraction, composition and peers (docs/math.md §3).
#include "core/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/matrix.hpp"
#include "test_util.hpp"

namespace gimbal {
namespace {

using test::maxAbsDiff;

// Agreement up to the sign ambiguity ε ≡ −ε.
double paramsDistance(const EulerParams& a, const EulerParams& b) {
  return std::min((a.toVector() - b.toVector()).norm(), (a.toVector() + b.toVector()).norm());
}

EulerParams randomParams(std::mt19937_64& rng) {
  return EulerParams::fromEigen(test::randomRotation(rng));
}

TEST(WorkedExample, SlideMatrixProjectsToSixtyDegreesAboutX) {
  Eigen::Matrix3d slide;
  slide << 1, 0, 0, 0, 0.5, -0.87, 0, 0.87, 0.5;
  // "Off orthonormal by about 0.007" (§3).
  EXPECT_NEAR(orthonormalityError(slide), 0.0069, 1e-4);
  const Eigen::Matrix3d R = nearestRotation(slide);
  EXPECT_LT(orthonormalityError(R), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  const RobustExtraction ex = fromActiveRobust(R);
  EXPECT_EQ(ex.branch, ExtractionBranch::Eps4);
  EXPECT_NEAR(ex.params.eps[0], 0.50, 0.005);
  EXPECT_NEAR(ex.params.eps[1], 0.0, 1e-15);
  EXPECT_NEAR(ex.params.eps[2], 0.0, 1e-15);
  EXPECT_NEAR(ex.params.eta, 0.87, 0.005);

  const RobustExtraction exact = fromActiveRobust(axisRotation(0, deg2rad(60)));
  EXPECT_NEAR(exact.params.eps[0], 0.5, 1e-15);
  EXPECT_NEAR(exact.params.eta, 0.8660254, 1e-7);
  EXPECT_NEAR(exact.params.eta, std::sqrt(3.0) / 2, 1e-15);
}

TEST(NearestRotation, LeavesRotationsAloneAndFixesReflections) {
  std::mt19937_64 rng(1);
  const Eigen::Matrix3d R = test::randomRotation(rng).toRotationMatrix();
  EXPECT_LT(maxAbsDiff(nearestRotation(R), R), 1e-14);
  EXPECT_LT(maxAbsDiff(nearestRotation(2.0 * R), R), 1e-14);
  const Eigen::Matrix3d flipped = R * Eigen::Vector3d(1, 1, -1).asDiagonal();
  EXPECT_NEAR(nearestRotation(flipped).determinant(), 1.0, 1e-14);
}

TEST(EulerParamsMatrix, ActiveIsTheTransposeOfPassive) {
  std::mt19937_64 rng(2);
  for (int n = 0; n < 100; ++n) {
    const EulerParams q = randomParams(rng);
    EXPECT_LT(maxAbsDiff(q.toActive(), q.toPassive().transpose()), 1e-15);
    EXPECT_LT(maxAbsDiff(q.toActive(), q.toEigen().toRotationMatrix()), 1e-15);
  }
}

TEST(EulerParamsMatrix, AxisAngleIsEulersTheorem) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const double phi = 1.9;
  const EulerParams q = EulerParams::fromAxisAngle(3.0 * axis, phi);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  // docs/math.md §3 (eq. 1): C = cos φ·1 + (1 − cos φ)·a aᵀ − sin φ·a×.
  const Eigen::Matrix3d C = std::cos(phi) * Eigen::Matrix3d::Identity() +
                            (1 - std::cos(phi)) * axis * axis.transpose() -
                            std::sin(phi) * skew(axis);
  EXPECT_LT(maxAbsDiff(q.toPassive(), C), 1e-15);
  EXPECT_LT(maxAbsDiff(q.toActive(), Eigen::AngleAxisd(phi, axis).toRotationMatrix()), 1e-15);
  const EulerParams::AxisAngle back = q.toAxisAngle();
  EXPECT_NEAR(back.angle, phi, 1e-15);
  EXPECT_LT((back.axis - axis).norm(), 1e-15);
  // A turn past π reads back as the shorter turn about the opposite axis.
  const EulerParams::AxisAngle wrapped =
      EulerParams::fromAxisAngle(axis, 2 * kPi - 0.5).toAxisAngle();
  EXPECT_NEAR(wrapped.angle, 0.5, 1e-14);
  EXPECT_LT((wrapped.axis + axis).norm(), 1e-14);
  EXPECT_EQ(EulerParams::identity().toAxisAngle().angle, 0.0);
  EXPECT_EQ(EulerParams::identity().toAxisAngle().axis, Eigen::Vector3d::UnitX());
}

TEST(Extraction, RobustAgreesWithEigenAndPicksTheLargestCandidate) {
  std::mt19937_64 rng(4);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Quaterniond peer = test::randomRotation(rng);
    const Eigen::Matrix3d R = peer.toRotationMatrix();
    const RobustExtraction ex = fromActiveRobust(R);
    EXPECT_GE(ex.params.eta, 0.0);
    EXPECT_LT(paramsDistance(ex.params, EulerParams::fromEigen(Eigen::Quaterniond(R))), 3e-15);
    EXPECT_LT(paramsDistance(ex.params, EulerParams::fromEigen(peer)), 3e-15);
    const Eigen::Vector4d v = peer.coeffs();  // (x, y, z, w): scalar last, like ε
    EXPECT_LT((ex.candidates - 4 * v.cwiseAbs2()).cwiseAbs().maxCoeff(), 1e-14);
    int largest = 0;
    v.cwiseAbs().maxCoeff(&largest);
    EXPECT_GE(std::abs(v[static_cast<int>(ex.branch)]), 0.5);
    if (v.cwiseAbs().maxCoeff() - v.cwiseAbs().minCoeff() > 1e-9) {
      EXPECT_EQ(static_cast<int>(ex.branch), largest) << v.transpose();
    }
  }
  // docs/math.md §3, the passive version, on the η branch:
  // ε = [C23 − C32, C31 − C13, C12 − C21]/(4η).
  const EulerParams q = EulerParams::fromAxisAngle(Eigen::Vector3d(2, -1, 1), 0.8);
  const Eigen::Matrix3d C = q.toPassive();
  const RobustExtraction fromC = fromPassiveRobust(C);
  ASSERT_EQ(fromC.branch, ExtractionBranch::Eps4);
  const Eigen::Vector3d seed002 =
      Eigen::Vector3d(C(1, 2) - C(2, 1), C(2, 0) - C(0, 2), C(0, 1) - C(1, 0)) /
      (4 * fromC.params.eta);
  EXPECT_LT((fromC.params.eps - seed002).norm(), 1e-15);
  EXPECT_LT((fromC.params.eps - q.eps).norm(), 1e-15);
  EXPECT_EQ(toString(ExtractionBranch::Eps1), "eps1");
  EXPECT_EQ(toString(ExtractionBranch::Eps4), "eps4");
}

TEST(Extraction, TraceFormFailsNearOneEightyDegreesRobustDoesNot) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  double traceAt1e6 = 0.0;
  for (double gap : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const EulerParams truth = EulerParams::fromAxisAngle(axis, kPi - gap);
    const Eigen::Matrix3d R = truth.toActive();
    const double robustError = paramsDistance(fromActiveRobust(R).params, truth);
    const double traceError = paramsDistance(fromActiveTrace(R), truth);
    EXPECT_LT(robustError, 1e-15) << gap;
    if (gap == 1e-6) traceAt1e6 = traceError;
    if (gap == 1e-8) {
      EXPECT_GT(traceError, 1e-2);
    }
  }
  EXPECT_GT(traceAt1e6, 1e-8);
  // Exactly 180° about x: 1 + trace = 0, so the trace form divides 0 by 0.
  const Eigen::Matrix3d halfTurn = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const EulerParams naive = fromActiveTrace(halfTurn);
  EXPECT_TRUE(std::isnan(naive.eps[0]));
  const RobustExtraction robust = fromActiveRobust(halfTurn);
  EXPECT_EQ(robust.branch, ExtractionBranch::Eps1);
  EXPECT_LT((robust.params.toVector() - Eigen::Vector4d(1, 0, 0, 0)).norm(), 1e-16);
  // The trace form is fine far from 180°.
  const EulerParams q = EulerParams::fromAxisAngle(axis, 1.0);
  EXPECT_LT(paramsDistance(fromActiveTrace(q.toActive()), q), 1e-15);
}

TEST(EulerAnglesToParams, ZxzClosedFormIsTheProductOfTheThreeTurns) {
  const EulerSequence zxz = *EulerSequence::parse("ZXZ");
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int n = 0; n < 200; ++n) {
    const double a = u(rng), b = u(rng), g = u(rng);
    const EulerParams closed = fromZXZ(a, b, g);
    EXPECT_LT((closed.toVector() - fromEuler(zxz, {a, b, g}).toVector()).norm(), 1e-15);
    EXPECT_LT(maxAbsDiff(closed.toActive(), eulerToMatrix(zxz, {a, b, g})), 1e-15);
  }
}

TEST(EulerAnglesToParams, AllSequencesMatchEigenTurnProductsAndRoundTrip) {
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (const std::string& name : EulerSequence::allNames()) {
    const EulerSequence seq = *EulerSequence::parse(name);
    const Eigen::Vector3d ang(u(rng), u(rng), u(rng));
    Eigen::Quaterniond turns[3];
    for (int n = 0; n < 3; ++n)
      turns[n] = Eigen::AngleAxisd(ang[n], Eigen::Vector3d::Unit(seq.axes[n]));
    const Eigen::Quaterniond peer =
        seq.intrinsic ? turns[0] * turns[1] * turns[2] : turns[2] * turns[1] * turns[0];
    const EulerParams q = fromEuler(seq, ang);
    EXPECT_LT(paramsDistance(q, EulerParams::fromEigen(peer)), 1e-15) << name;
    const EulerSolution sol = toEuler(q, seq);
    EXPECT_LT(paramsDistance(fromEuler(seq, sol.angles), q), 1e-14) << name;
  }
}

TEST(Composition, PassiveProductIsHamiltonAndMatchesTheMatrices) {
  std::mt19937_64 rng(10);
  for (int n = 0; n < 200; ++n) {
    const EulerParams q1 = randomParams(rng), q2 = randomParams(rng);
    const EulerParams q3 = composePassive(q1, q2);
    // Peer: Eigen's Hamilton product.
    const Eigen::Quaterniond peer = q1.toEigen() * q2.toEigen();
    EXPECT_LT((q3.toVector() - EulerParams::fromEigen(peer).toVector()).norm(), 1e-15);
    // docs/math.md §3, composition (Q and Q̄): [ε3; η3] = Q(q2)·[ε1; η1] = Q̄(q1)·[ε2; η2].
    EXPECT_LT((compositionQ(q2) * q1.toVector() - q3.toVector()).norm(), 1e-15);
    EXPECT_LT((compositionQbar(q1) * q2.toVector() - q3.toVector()).norm(), 1e-15);
    // Rotation 1 then rotation 2: passive C3 = C2·C1, active R3 = R1·R2. Each entry of a
    // matrix from a quaternion carries a few ulp of rounding and the product sums three of
    // them, so the bound is 16 ulp of 1; how many of them show depends on the order the
    // compiler gives Eigen's sums (clang -O1 reaches 1.07e-15, gcc -O3 stays under 1e-15).
    const double productBound = 16 * std::numeric_limits<double>::epsilon();
    EXPECT_LT(maxAbsDiff(q3.toPassive(), q2.toPassive() * q1.toPassive()), productBound);
    EXPECT_LT(maxAbsDiff(q3.toActive(), q1.toActive() * q2.toActive()), productBound);
  }
}

TEST(Composition, ErrorQuaternionIsCTimesCdTranspose) {
  std::mt19937_64 rng(12);
  const EulerParams q = randomParams(rng), qd = randomParams(rng);
  const EulerParams qe = errorQuaternion(q, qd);
  EXPECT_LT(maxAbsDiff(qe.toPassive(), q.toPassive() * qd.toPassive().transpose()), 1e-15);
  EXPECT_LT(paramsDistance(errorQuaternion(q, q), EulerParams::identity()), 1e-15);
}

TEST(EulerParamsBasics, NormCanonicalAndVectorLayout) {
  const EulerParams q = EulerParams::fromVector({0.1, 0.2, 0.3, -0.9});
  EXPECT_EQ(q.eps, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(q.eta, -0.9);
  EXPECT_EQ(q.toVector(), Eigen::Vector4d(0.1, 0.2, 0.3, -0.9));
  EXPECT_NEAR(q.norm(), std::sqrt(0.95), 1e-15);
  EXPECT_NEAR(q.normalized().norm(), 1.0, 1e-15);
  EXPECT_EQ(q.canonical().toVector(), Eigen::Vector4d(-0.1, -0.2, -0.3, 0.9));
  const Eigen::Quaterniond e = q.toEigen();
  EXPECT_EQ(e.w(), -0.9);
  EXPECT_EQ(e.x(), 0.1);
  EXPECT_EQ(EulerParams::fromEigen(e).toVector(), q.toVector());
  const Eigen::Vector3d v(1, 2, 3), w(-0.5, 0.25, 2);
  EXPECT_LT((skew(v) * w - v.cross(w)).norm(), 1e-15);
}

// Issue 13: 10^k times an axis or a quaternion, for every k the doubles allow, is the same
// rotation to rounding; norm() scales with it.
TEST(ScaledNorms, AxesAndQuaternionsScaledByPowersOfTenGiveTheSameRotation) {
  std::mt19937_64 rng(13);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int k = -300; k <= 300; ++k) {
    const double scale = std::pow(10.0, k);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::Vector3d axis(n(rng), n(rng), n(rng));
      const double phi = angle(rng);
      const EulerParams turn = EulerParams::fromAxisAngle(axis, phi);
      const EulerParams scaledTurn = EulerParams::fromAxisAngle(scale * axis, phi);
      ASSERT_LE((scaledTurn.toVector() - turn.toVector()).cwiseAbs().maxCoeff(), 1e-15) << k;

      const Eigen::Vector4d v(n(rng), n(rng), n(rng), n(rng));
      const EulerParams q = EulerParams::fromVector(v), scaled = EulerParams::fromVector(scale * v);
      ASSERT_NEAR(scaled.norm() / scale, v.norm(), 1e-15 * v.norm()) << k;
      const EulerParams unit = scaled.normalized();
      ASSERT_LE((unit.toVector() - q.normalized().toVector()).cwiseAbs().maxCoeff(), 1e-15) << k;
      ASSERT_NEAR(unit.norm(), 1.0, 1e-15) << k;
    }
  }
  // The peer for the unscaled input: Eigen's angle-axis.
  const Eigen::Vector3d axis(0.3, -2.0, 0.7);
  EXPECT_LT(maxAbsDiff(EulerParams::fromAxisAngle(1e300 * axis, 1.1).toActive(),
                       Eigen::AngleAxisd(1.1, axis.normalized()).toRotationMatrix()),
            1e-15);
}

TEST(ScaledNorms, SubnormalEntriesAreNumbers) {
  // 1e-310 is subnormal: squared, it is 0, yet it still points somewhere.
  const EulerParams tiny = EulerParams::fromAxisAngle({1e-310, 1e-310, 0}, kPi / 2);
  const EulerParams plain = EulerParams::fromAxisAngle({1, 1, 0}, kPi / 2);
  EXPECT_LE((tiny.toVector() - plain.toVector()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(orthonormalityError(tiny.toActive()), 1e-15);
  const EulerParams q = EulerParams::fromVector({1e-310, 0, 0, 1e-310});
  EXPECT_GT(q.norm(), 0.0);
  EXPECT_LE((q.normalized().toVector() - Eigen::Vector4d(1, 0, 0, 1) / std::sqrt(2.0))
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
  // A turn so small that |ε|² underflows keeps its axis and angle.
  const Eigen::Vector3d axis = Eigen::Vector3d(2, -1, 2) / 3;
  const EulerParams::AxisAngle back = EulerParams::fromAxisAngle(axis, 1e-170).toAxisAngle();
  EXPECT_LT((back.axis - axis).norm(), 1e-15);
  EXPECT_NEAR(back.angle / 1e-170, 1.0, 1e-15);
}

TEST(ScaledNorms, DeterminantSignAtExtremeMagnitudes) {
  std::mt19937_64 rng(15);
  const Eigen::Matrix3d R = test::randomRotation(rng).toRotationMatrix();
  const Eigen::Matrix3d reflection = R * Eigen::Vector3d(1, 1, -1).asDiagonal();
  for (double scale : {1e-300, 1e-160, 1.0, 1e160, 1e300}) {
    EXPECT_TRUE(hasPositiveDeterminant(scale * R)) << scale;
    EXPECT_FALSE(hasPositiveDeterminant(scale * reflection)) << scale;
    // The nearest rotation does not depend on the scale either.
    EXPECT_LT(maxAbsDiff(nearestRotation(scale * R), R), 1e-14) << scale;
  }
  EXPECT_FALSE(hasPositiveDeterminant(Eigen::Matrix3d::Zero()));
}

TEST(Slerp, FollowsTheShortArcAndMatchesEigen) {
  std::mt19937_64 rng(14);
  for (int n = 0; n < 100; ++n) {
    const EulerParams a = randomParams(rng), b = randomParams(rng);
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
      const EulerParams s = slerp(a, b, t);
      EXPECT_NEAR(s.norm(), 1.0, 1e-15);
      const Eigen::Quaterniond peer = a.toEigen().slerp(t, b.toEigen());
      EXPECT_LT(paramsDistance(s, EulerParams::fromEigen(peer)), 1e-13) << t;
    }
  }
  // Through −b is the same rotation: the path must not take the long way round.
  const EulerParams a = EulerParams::identity();
  const EulerParams b = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitZ(), 0.4);
  const EulerParams mid = slerp(a, EulerParams{-b.eps, -b.eta}, 0.5);
  EXPECT_NEAR(mid.toAxisAngle().angle, 0.2, 1e-15);
  EXPECT_LT(paramsDistance(slerp(a, a, 0.3), a), 1e-16);
}

}  // namespace
}  // namespace gimbal
