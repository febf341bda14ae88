// A sequence's three elementary turns one after another (docs/math.md §1, one turn at a
// time): the rotation after 0, 1, 2 or 3 of them, each turn's axis in the world as it is
// made, and the Euler parameters built factor by factor.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal {

// The turns are made in the order written, turn i by the written angle i, for intrinsic
// and extrinsic sequences alike: intrinsic "ZYX" turns about z, then the new y′, then the
// newest x″; extrinsic "xyz" about the fixed x, then the fixed y, then the fixed z.
struct SequenceTurns {
  EulerSequence sequence;
  Eigen::Vector3d angles;  // radians, written order
  // The rotation after k whole turns, k = 0..3 (after[3] = eulerToMatrix), and its Euler
  // parameters as the product of the factors so far (not made canonical).
  std::array<Eigen::Matrix3d, 4> after;
  std::array<EulerParams, 4> productAfter;
  // Turn i's own quaternion, about its sequence axis by its angle; it multiplies the product
  // so far from the right (intrinsic: P_k = P_{k−1} ⊗ q_k) or the left (extrinsic:
  // P_k = q_k ⊗ P_{k−1}).
  std::array<EulerParams, 3> factor;
  // The world direction turn i is made about: the moved frame's axis, after[i]·e (intrinsic),
  // or the fixed axis e (extrinsic). Every turn is a rotation about it applied from the
  // left: after[i+1] = R(axis[i], angle i)·after[i].
  std::array<Eigen::Vector3d, 3> axis;
  // The name of the axis turn i is made about, as the notes write it: "z", "y′", "x″" for
  // intrinsic Z-Y-X (the moved axes), "x", "y", "z" for extrinsic x-y-z (the fixed ones).
  std::string axisName(int i) const;

  // The angle between turn 3's axis and turn 1's as it then stands (firstAxisAtThird), as
  // lines: 0 at lock, radians.
  double thirdFromFirst() const;

  // Turn 1's axis as it stands when turn 3 is made: unmoved for intrinsic sequences (later
  // turns about moving axes leave it), carried by turn 2 for extrinsic ones. At gimbal lock
  // it is parallel to axis[2], and turns 1 and 3 add (or subtract) as one.
  Eigen::Vector3d firstAxisAtThird;

  static SequenceTurns of(const EulerSequence& sequence, const Eigen::Vector3d& angles);

  // The rotation part way: `turns` in [0, 3], whole turns done and the next one the
  // fraction through (1.5: the first turn and half the second). Equal to the sequence with
  // the later angles zero and the current one scaled.
  Eigen::Matrix3d at(double turns) const;
};

// The written angles after `turns` turns: angle i scaled by clamp(turns − i, 0, 1).
Eigen::Vector3d anglesAfterTurns(const Eigen::Vector3d& angles, double turns);

}  // namespace gimbal
