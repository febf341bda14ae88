#include "rotation_input/rotation_input.hpp"

#include <cmath>

#include "core/matrix.hpp"
#include "text/number_text.hpp"
#include "text/printable.hpp"

namespace gimbal::rotation_input {

void checkAngleDegrees(double degrees) {
  if (!std::isfinite(degrees) || std::abs(degrees) > kMaxAngleDegrees) {
    throw InputError("must be finite and within ±" + numberText(kMaxAngleDegrees) +
                     " degrees, got " + numberText(degrees));
  }
}

EulerSequence parseSequence(std::string_view name) {
  if (const std::optional<EulerSequence> sequence = EulerSequence::parse(std::string(name))) {
    return *sequence;
  }
  throw InputError("unknown Euler sequence " + quoteValue(name) +
                   "; valid: " + EulerSequence::allNamesText());
}

Repaired<Eigen::Matrix3d> readMatrix(const Eigen::Matrix3d& m, const RepairPolicy& policy) {
  if (!hasPositiveDeterminant(m)) {
    // At extreme magnitudes det M itself underflows to 0 or overflows to NaN.
    const double det = m.determinant();
    throw InputError("the matrix has det " +
                     (std::isfinite(det) && det != 0.0 ? formatMeasure(det) + " " : "") +
                     "<= 0: a reflection, not a rotation");
  }
  const double off = orthonormalityError(m);
  if (off > kRepairLimit && !policy.anyDistance) {
    throw InputError("the matrix is off orthonormal by " + formatMeasure(off) +
                     " (max |M^T M - I|)" + std::string(policy.refusalHint));
  }
  if (off <= kWarnThreshold) return {m, std::nullopt};
  return {nearestRotation(m), "the matrix is off orthonormal by " + formatMeasure(off) +
                                  " (max |M^T M - I|); using the nearest rotation"};
}

Repaired<EulerParams> readQuaternion(const Eigen::Vector4d& e, const RepairPolicy& policy) {
  const EulerParams q = EulerParams::fromVector(e);
  const double norm = q.norm();
  if (norm == 0.0) throw InputError("the zero quaternion is not a rotation");
  const double off = std::abs(norm - 1.0);
  if (off > kRepairLimit && !policy.anyDistance) {
    throw InputError("the quaternion's norm is " + formatMeasure(norm) + ", not 1" +
                     std::string(policy.refusalHint));
  }
  if (off <= kWarnThreshold) return {q.normalized(), std::nullopt};
  return {q.normalized(), "the quaternion's norm is " + formatMeasure(norm) + " (off by " +
                              formatMeasure(off) + "); normalising it"};
}

EulerParams readAxisAngle(const Eigen::Vector3d& axis, double angle) {
  if (axis.cwiseAbs().maxCoeff() == 0.0) {
    throw InputError("the axis of an axis-angle must be nonzero");
  }
  return EulerParams::fromAxisAngle(axis, angle);
}

double degreesToRadians(double degrees) { return deg2rad(std::remainder(degrees, 360.0)); }

}  // namespace gimbal::rotation_input
