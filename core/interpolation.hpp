// Three ways from one attitude to another (docs/math.md §6): linear in the Euler angles of a
// sequence, slerp (a constant-rate turn about one fixed axis, a great circle on the unit
// quaternion sphere), and nlerp (the normalised straight line between the quaternions: the
// same arc as slerp, at an uneven rate). The path parameter s runs from 0 at A to 1 at B.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal {

enum class Interpolation { EulerLinear, Slerp, Nlerp };
inline constexpr Interpolation kInterpolations[] = {Interpolation::EulerLinear,
                                                    Interpolation::Slerp, Interpolation::Nlerp};
std::string_view toString(Interpolation method);  // "euler", "slerp", "nlerp"

struct InterpolationEnds {
  EulerSequence sequence;
  Eigen::Vector3d from = Eigen::Vector3d::Zero();  // A's angles, radians, in the order written
  Eigen::Vector3d to = Eigen::Vector3d::Zero();    // B's
  // Slerp and nlerp start from q_B negated when q_A·q_B < 0 (the same attitude, on q_A's
  // half of the quaternion sphere), which makes them take the shorter way round.
  bool shortWay = true;
};

// The quaternions slerp and nlerp run between: fromEuler of A and of B, and whether q_B was
// negated to lie in q_A's hemisphere.
struct QuaternionEnds {
  EulerParams a, b;
  bool flipped = false;
};
QuaternionEnds quaternionEnds(const InterpolationEnds& ends);

// The turn that takes a to b as they are given, b = a ⊗ exp(angle·axis/2): its axis in a's
// body frame (x when there is none) and its angle in [0, 2π]; past π it is the long way.
struct Turn {
  Eigen::Vector3d axis;
  double angle;
};
Turn turnBetween(const EulerParams& a, const EulerParams& b);

// nlerp normalises the straight line p(s) between the quaternions, so it is undefined where
// that line passes through the zero quaternion: only from q_A to q_B = −q_A (the long way
// from an attitude to itself), at s = ½. Closer to zero than this, |p| is rounding, not a
// direction (docs/math.md §6).
inline constexpr double kNlerpUndefinedBelow = 1e-9;
// Whether nlerp is defined at s: |p(s)| ≥ kNlerpUndefinedBelow. Every method but nlerp is
// defined everywhere.
bool isDefined(Interpolation method, const InterpolationEnds& ends, double s);

// The attitude at s ∈ [0, 1]. Where nlerp is undefined, its attitude on both sides: q_A's
// (q_B is q_A's attitude there, within rounding).
EulerParams interpolate(Interpolation method, const InterpolationEnds& ends, double s);

// |ω| at s, radians per unit of s, from each path's exact derivative: the gimbal axes times
// the constant Euler-angle rates, the turn's angle for slerp, and for nlerp q = p/|p| with
// p the straight line, |ω| = 2|q̇|. None where the path is undefined (isDefined).
std::optional<double> angularSpeed(Interpolation method, const InterpolationEnds& ends, double s);

// The angle turned along the path from s0 to s1, ∫|ω| ds, radians. Slerp's and nlerp's are
// exact: both run along one great circle of the quaternion sphere without turning back, so
// the angle is that of the arc between the path's ends (for nlerp none if the path is
// undefined between them). The Euler path's is composite Simpson over `intervals`, rounded
// up to an even number.
std::optional<double> pathLength(Interpolation method, const InterpolationEnds& ends,
                                 double s0 = 0.0, double s1 = 1.0, int intervals = 1024);

// The angle between two attitudes, radians in [0, π]: the shortest turn from one to the other.
double angleBetween(const EulerParams& a, const EulerParams& b);

}  // namespace gimbal
