// A sequence turn by turn (core/turns.hpp), against Eigen's AngleAxisd products for all 24
// sequence strings: the partial rotations, each turn's world axis, the quaternion built
// factor by factor with Q and Q̄, the two kinds ending on one body, and the lock.
#include "core/turns.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "core/gimbal_model.hpp"

namespace gimbal {
namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

const Vector3d kAngles{deg2rad(35.0), deg2rad(-50.0), deg2rad(120.0)};

// Eigen's peer: the first k turns (turn i by `angles[i]`, a fraction `last` of the k-th),
// about the moving axes (intrinsic, multiplied on the right) or the fixed ones (extrinsic,
// on the left).
Matrix3d eigenTurns(const EulerSequence& seq, const Vector3d& angles, int k, double last = 1.0) {
  Matrix3d R = Matrix3d::Identity();
  for (int i = 0; i < k; ++i) {
    const double angle = angles[i] * (i == k - 1 ? last : 1.0);
    const Matrix3d turn = AngleAxisd(angle, Vector3d::Unit(seq.axes[i])).toRotationMatrix();
    R = seq.intrinsic ? Matrix3d(R * turn) : Matrix3d(turn * R);
  }
  return R;
}

class EverySequence : public ::testing::TestWithParam<std::string> {
 protected:
  EulerSequence seq = *EulerSequence::parse(GetParam());
};

TEST_P(EverySequence, PartialRotationsAreEigensProducts) {
  const SequenceTurns t = SequenceTurns::of(seq, kAngles);
  for (int k = 0; k <= 3; ++k) {
    EXPECT_TRUE(t.after[k].isApprox(eigenTurns(seq, kAngles, k), 1e-12)) << "after " << k;
    EXPECT_TRUE(t.at(k).isApprox(t.after[k], 1e-12)) << "at " << k;
  }
  EXPECT_TRUE(t.after[3].isApprox(eulerToMatrix(seq, kAngles), 1e-12));
  // Part way: the first turn done, the second 40 % through.
  EXPECT_TRUE(t.at(1.4).isApprox(eigenTurns(seq, kAngles, 2, 0.4), 1e-12));
  EXPECT_TRUE(t.at(0.25).isApprox(eigenTurns(seq, kAngles, 1, 0.25), 1e-12));
}

// Each turn is a rotation about its world axis, applied from the left; intrinsic turns'
// axes are the moved frame's, extrinsic ones the fixed axes.
TEST_P(EverySequence, EachTurnIsAboutItsWorldAxis) {
  const SequenceTurns t = SequenceTurns::of(seq, kAngles);
  for (int i = 0; i < 3; ++i) {
    const Matrix3d turn = AngleAxisd(kAngles[i], t.axis[i]).toRotationMatrix();
    EXPECT_TRUE(t.after[i + 1].isApprox(turn * t.after[i], 1e-12)) << "turn " << i + 1;
    const Vector3d expected =
        seq.intrinsic ? Vector3d(t.after[i].col(seq.axes[i])) : Vector3d::Unit(seq.axes[i]);
    EXPECT_TRUE(t.axis[i].isApprox(expected, 1e-12)) << "turn " << i + 1;
  }
}

// The product so far as the notes write it: A ⊗ B = Q(B)·A = Q̄(A)·B (docs/math.md §3).
TEST_P(EverySequence, QuaternionFactorByFactor) {
  const SequenceTurns t = SequenceTurns::of(seq, kAngles);
  for (int k = 1; k <= 3; ++k) {
    EXPECT_TRUE(t.productAfter[k].toActive().isApprox(t.after[k], 1e-12)) << k;
    const EulerParams& left = seq.intrinsic ? t.productAfter[k - 1] : t.factor[k - 1];
    const EulerParams& right = seq.intrinsic ? t.factor[k - 1] : t.productAfter[k - 1];
    const Eigen::Vector4d product = t.productAfter[k].toVector();
    EXPECT_TRUE((compositionQ(right) * left.toVector()).isApprox(product, 1e-12)) << k;
    EXPECT_TRUE((compositionQbar(left) * right.toVector()).isApprox(product, 1e-12)) << k;
  }
}

// Intrinsic ZYX (α, β, γ) and extrinsic xyz (γ, β, α) take different roads to one body.
TEST_P(EverySequence, TheOtherKindEndsOnTheSameBody) {
  EulerSequence other = seq;
  double first = kAngles[0], third = kAngles[2];
  switchKind(other, first, third);
  const SequenceTurns a = SequenceTurns::of(seq, kAngles);
  const SequenceTurns b = SequenceTurns::of(other, Vector3d(first, kAngles[1], third));
  EXPECT_TRUE(a.after[3].isApprox(b.after[3], 1e-12));
  EXPECT_FALSE(a.after[1].isApprox(b.after[1], 1e-3)) << "the first turns are different";
}

// At lock turn 1's axis, as it stands when turn 3 is made, is turn 3's axis; away from lock
// the sine of the angle between them is |det[a1 a2 a3]|.
TEST_P(EverySequence, AtLockTheThirdAxisLandsOnTheFirst) {
  for (const double middle :
       seq.isProperEuler() ? std::vector<double>{0.0, 180.0} : std::vector<double>{90.0, -90.0}) {
    const SequenceTurns t =
        SequenceTurns::of(seq, Vector3d(kAngles[0], deg2rad(middle), kAngles[2]));
    EXPECT_NEAR(t.firstAxisAtThird.cross(t.axis[2]).norm(), 0.0, 1e-12) << middle;
  }
  const SequenceTurns t = SequenceTurns::of(seq, kAngles);
  EXPECT_NEAR(t.firstAxisAtThird.cross(t.axis[2]).norm(), std::abs(gimbalAxes(seq, kAngles).det),
              1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllStrings, EverySequence, ::testing::ValuesIn(EulerSequence::allNames()),
                         [](const auto& info) { return info.param; });

TEST(SequenceTurnsNames, TheMovedAxesArePrimedTheFixedOnesNot) {
  const Vector3d a(0.1, 0.2, 0.3);
  const SequenceTurns zyx = SequenceTurns::of(*EulerSequence::parse("ZYX"), a);
  EXPECT_EQ(zyx.axisName(0) + " " + zyx.axisName(1) + " " + zyx.axisName(2), "z y′ x″");
  const SequenceTurns xyz = SequenceTurns::of(*EulerSequence::parse("xyz"), a);
  EXPECT_EQ(xyz.axisName(0) + " " + xyz.axisName(1) + " " + xyz.axisName(2), "x y z");
  // Z-Y-X at β = 60°: x″ is 30° from z (90° − β).
  const SequenceTurns at60 =
      SequenceTurns::of(*EulerSequence::parse("ZYX"), Vector3d(0.4, deg2rad(60), 0.5));
  EXPECT_NEAR(rad2deg(at60.thirdFromFirst()), 30.0, 1e-12);
}

TEST(AnglesAfterTurns, ScalesTheTurnInProgress) {
  const Vector3d a(10, 20, 30);
  EXPECT_TRUE(anglesAfterTurns(a, 0).isZero());
  EXPECT_TRUE(anglesAfterTurns(a, 1.5).isApprox(Vector3d(10, 10, 0)));
  EXPECT_TRUE(anglesAfterTurns(a, 3).isApprox(a));
  EXPECT_TRUE(anglesAfterTurns(a, 7).isApprox(a));
}

}  // namespace
}  // namespace gimbal
