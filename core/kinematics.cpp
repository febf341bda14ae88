#include "core/kinematics.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "core/scaled_norm.hpp"

namespace gimbal {

Eigen::Vector4d quaternionRate(const EulerParams& q, const Eigen::Vector3d& omegaBody) {
  // docs/math.md §4 (eq. 9).
  Eigen::Vector4d rate;
  rate.head<3>() = 0.5 * (-omegaBody.cross(q.eps) + q.eta * omegaBody);
  rate[3] = -0.5 * omegaBody.dot(q.eps);
  return rate;
}

EulerRates eulerRates(const EulerSequence& seq, const Eigen::Vector3d& angles,
                      const Eigen::Vector3d& omegaBody, double tolerance) {
  const GimbalAxes g = gimbalAxes(seq, angles);
  EulerRates out;
  // α̇ a1 + β̇ a2 + γ̇ a3 = ω_world = R ω_body (§1); the axes are in intrinsic order.
  const Eigen::Vector3d omegaWorld = eulerToMatrix(seq, angles) * omegaBody;
  out.middle = g.axes.col(1).dot(omegaWorld);
  if (std::abs(g.det) < tolerance) {
    out.singular = true;
    return out;
  }
  const Eigen::Vector3d r = g.axes.partialPivLu().solve(omegaWorld);
  out.rates = seq.intrinsic ? r : Eigen::Vector3d(r[2], r[1], r[0]);
  return out;
}

AxisAngleRates axisAngleRates(const Eigen::Vector3d& axis, double angle,
                              const Eigen::Vector3d& omegaBody, double tolerance) {
  AxisAngleRates out;
  const double half = std::sin(angle / 2);
  if (std::abs(half) < tolerance) {
    out.singular = true;
    return out;
  }
  const Eigen::Matrix3d across = skew(axis);
  out.axisRate = 0.5 * (across - std::cos(angle / 2) / half * across * across) * omegaBody;
  out.angleRate = axis.dot(omegaBody);
  return out;
}

Eigen::Matrix3d rateMatrix(const EulerSequence& seq, const Eigen::Vector3d& angles) {
  Eigen::Matrix3d axes = gimbalAxes(seq, angles).axes;  // intrinsic order
  if (!seq.intrinsic) axes.col(0).swap(axes.col(2));
  return eulerToMatrix(seq, angles).transpose() * axes;
}

EulerParams integrateExact(const EulerParams& q, const Eigen::Vector3d& omegaBody, double h) {
  // exp(ωh/2) is the turn by |ω|h about ω (§4).
  const double angle = scaledNorm(omegaBody) * h;
  if (angle == 0.0) return q;
  return q * EulerParams::fromAxisAngle(omegaBody, angle);
}

EulerParams integrateRK4(const EulerParams& q, const Eigen::Vector3d& omegaBody, double h) {
  const auto f = [&](const Eigen::Vector4d& v) {
    return quaternionRate(EulerParams::fromVector(v), omegaBody);
  };
  const Eigen::Vector4d y = q.toVector();
  const Eigen::Vector4d k1 = f(y);
  const Eigen::Vector4d k2 = f(y + h / 2 * k1);
  const Eigen::Vector4d k3 = f(y + h / 2 * k2);
  const Eigen::Vector4d k4 = f(y + h * k3);
  return EulerParams::fromVector(y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)).normalized();
}

double longestStableStep(const Eigen::Vector3d& omegaBody) {
  const double rate = scaledNorm(omegaBody) / 2.0;
  return rate > 0.0 ? kRk4StableProduct / rate : std::numeric_limits<double>::infinity();
}

}  // namespace gimbal
