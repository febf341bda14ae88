// Rotations typed by a person: the one place that reads an Euler sequence's name, angles,
// quaternions, matrices and axes from untrusted input and says in one line what is wrong.
// `convert`, `simulate`, `snapshot` and the state file all read through it, so the same
// input is refused (or repaired) with the same limit and the same words everywhere.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal::rotation_input {

// What is wrong with the input, in one printable line; each caller adds where it was (an
// option, a state file's key) and turns it into its own kind of error.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A slide's numbers are a little off: a matrix up to this far from orthonormal (max
// |MᵀM − I|) or a quaternion this far from unit length is repaired, with a warning; beyond
// it only when the caller allows it (convert's --orthonormalize and --normalize).
inline constexpr double kRepairLimit = 0.01;
// Deviations below this are rounding in the typed digits and worth no warning.
inline constexpr double kWarnThreshold = 1e-9;

// The largest angle a state or a simulation starts from, degrees: far beyond any lesson, and
// small enough that degrees to radians and sin/cos stay exact to ~1e-10°. (convert reads a
// rotation, not a state, and reduces any finite angle instead: degreesToRadians.)
inline constexpr double kMaxAngleDegrees = 1e6;

// InputError "must be finite and within ±1e+06 degrees, got 1e+07" unless `degrees` is;
// the caller puts the name of what it read in front.
void checkAngleDegrees(double degrees);

// "ZYX", "zyx", "Z-Y-X", ... (EulerSequence::parse); InputError naming the valid ones.
EulerSequence parseSequence(std::string_view name);

// A value read, and the warning its repair deserves (none when it needed none).
template <class T>
struct Repaired {
  T value;
  std::optional<std::string> warning;
};

// How far from a rotation an input may be: within kRepairLimit, or any distance (convert's
// --orthonormalize and --normalize), and what a refusal adds to say what to do instead.
struct RepairPolicy {
  bool anyDistance = false;
  std::string_view refusalHint;  // "; pass --normalize to scale it to unit length"
};

// A rotation matrix: det > 0 (a reflection is refused) and within the policy's distance of
// orthonormal; repaired to the nearest rotation. Any finite magnitude is read by its scaled
// determinant.
Repaired<Eigen::Matrix3d> readMatrix(const Eigen::Matrix3d& m, const RepairPolicy& policy);
// Euler parameters (ε1, ε2, ε3, ε4), scalar last: nonzero and within the policy's distance of
// unit length; normalised. The norm is scaled, so 1e-300 and 1e300 read as well as 1.
Repaired<EulerParams> readQuaternion(const Eigen::Vector4d& e, const RepairPolicy& policy);
// A turn by `angle` radians about `axis`, which may have any finite nonzero length (1e-200
// as well as 1e200).
EulerParams readAxisAngle(const Eigen::Vector3d& axis, double angle);

// An angle of a rotation in degrees as radians, reduced modulo 360° first, which is exact:
// 2¹⁰⁰ degrees is the 16° it is, not the rounding error of 2¹⁰⁰·π/180. For what only a
// rotation reads (convert's input). Angles that are a state are converted as they are
// (deg2rad): simulate's Euler path from 0° to 360° turns once, and a run started 350° about z
// starts from the other quaternion of the pair than one started at −10°.
double degreesToRadians(double degrees);

}  // namespace gimbal::rotation_input
