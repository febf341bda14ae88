// The Euler gimbal's model, derived once from a sequence and its three angles: the matrix,
// the inverse problem's solution (lock, determined combination), the gimbal axes, the Euler
// parameters by the robust extraction, and the ring nesting (docs/math.md §1–§3). The gimbal
// and rates labs' scenes, panels and lessons all read it.
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal {

struct GimbalModel {
  EulerSequence sequence;
  Eigen::Vector3d angles;  // radians, in the order the sequence is written
  Eigen::Matrix3d R;       // active
  EulerSolution solution;  // matrixToEuler(sequence, R)
  GimbalAxes axes;
  // The matrix the panel shows (R, or C = Rᵀ when passive) and its robust extraction.
  bool passive = false;
  Eigen::Matrix3d shown;
  RobustExtraction extraction;
  // The entries of `shown` that stay put when α and γ change separately (by 0.3 and
  // 0.7 rad): at lock those depend on β alone, the others only on the determined
  // combination.
  Eigen::Matrix<bool, 3, 3> fixedByLock;
  // The rings nest in the intrinsic order: an extrinsic sequence is its reversed intrinsic
  // twin with the angles reversed too (EulerSequence::toIntrinsic). `writtenIndex[ring]`
  // is the written angle that turns that ring.
  EulerSequence nested;
  Eigen::Vector3d nestedAngles;
  std::array<int, 3> writtenIndex;
  // q of R as the Hamilton product of the three elemental turns, in the nested order:
  // factors[0] ⊗ factors[1] ⊗ factors[2] (q_z(α) ⊗ q_y(β) ⊗ q_x(γ) for Z-Y-X), and the
  // product made canonical (ε4 ≥ 0) as the robust extraction's ε of R is.
  std::array<EulerParams, 3> factors;
  EulerParams product;

  // The middle angle's distance from lock, degrees, from the angle in degrees as given
  // (lockDistanceDeg), so that thresholds see the angle as typed.
  double lockDistanceDeg = 0.0;

  bool locked() const { return solution.gimbalLock; }
  // Within 1° of lock but not at it: the readouts show more digits and the rate factor.
  bool nearLock() const { return !locked() && lockDistanceDeg < 1.0; }

  // `anglesDeg` in the order written; `passive`: the panel shows C = Rᵀ.
  static GimbalModel of(const EulerSequence& sequence, const Eigen::Vector3d& anglesDeg,
                        bool passive = false);
};

// The matrix of the sequence with α and γ (degrees, as written) moved by the given degrees:
// what the lock lessons and the panel's pinned-entry test compare against.
Eigen::Matrix3d matrixWithOffsets(const EulerSequence& sequence, const Eigen::Vector3d& anglesDeg,
                                  double dAlphaDeg, double dGammaDeg);

// Intrinsic ↔ extrinsic with the same rotation: the letters and the angles reversed
// (ZYX (α, β, γ) is xyz (γ, β, α), docs/math.md conventions), so nothing moves. `first`
// and `third` are the angles in the order written.
void switchKind(EulerSequence& sequence, double& first, double& third);

// The distance of a middle angle β (degrees) from lock (±90° for Tait–Bryan, 0° or 180°
// for proper Euler), degrees. Exact for the double given: no trip through radians, so
// β = 70 is exactly 20° from lock.
double lockDistanceDeg(const EulerSequence& sequence, double betaDeg);

// How the notes name the angles (in the order written) and the axes.
inline const char* const kAngleNames[3] = {"α", "β", "γ"};
inline const char* const kAxisNames[3] = {"X", "Y", "Z"};

// "α−γ" or "α+γ": the combination that stays determined at lock.
const char* combinationSymbol(LockCombination combination);

}  // namespace gimbal
