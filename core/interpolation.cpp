#include "core/interpolation.hpp"

#include <algorithm>
#include <cmath>

namespace gimbal {

namespace {

Eigen::Vector3d lerp(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double s) {
  return (1 - s) * a + s * b;
}

// The straight line between the quaternions, before normalising.
Eigen::Vector4d chord(const QuaternionEnds& q, double s) {
  return (1 - s) * q.a.toVector() + s * q.b.toVector();
}

double eulerSpeed(const InterpolationEnds& ends, double s) {
  const GimbalAxes g = gimbalAxes(ends.sequence, lerp(ends.from, ends.to, s));
  // The axes are in intrinsic order: for an extrinsic sequence a1 turns the third written angle.
  Eigen::Vector3d rates = ends.to - ends.from;
  if (!ends.sequence.intrinsic) rates.reverseInPlace();
  return (g.axes * rates).norm();
}

double nlerpSpeed(const InterpolationEnds& ends, double s) {
  const QuaternionEnds q = quaternionEnds(ends);
  const Eigen::Vector4d p = chord(q, s);
  const Eigen::Vector4d pDot = q.b.toVector() - q.a.toVector();
  const double length = p.norm();
  const Eigen::Vector4d unit = p / length;
  // d(p/|p|)/ds: the part of ṗ across p, over |p|.
  return 2 * (pDot - unit * unit.dot(pDot)).norm() / length;
}

// The rotation angle between unit quaternions u and v along the great circle through them:
// twice their angle on the sphere, 2·2·atan2(|u − v|, |u + v|), accurate near 0 and 2π.
double arcTurn(const Eigen::Vector4d& u, const Eigen::Vector4d& v) {
  return 4 * std::atan2((u - v).norm(), (u + v).norm());
}

// The s ∈ [0, 1] where the chord comes nearest the zero quaternion.
double nearestToZero(const QuaternionEnds& q) {
  const Eigen::Vector4d d = q.b.toVector() - q.a.toVector();
  const double dd = d.squaredNorm();
  return dd == 0.0 ? 0.0 : std::clamp(-q.a.toVector().dot(d) / dd, 0.0, 1.0);
}

double eulerLength(const InterpolationEnds& ends, double s0, double s1, int intervals) {
  const int n = intervals + intervals % 2;
  const double h = (s1 - s0) / n;
  double sum = eulerSpeed(ends, s0) + eulerSpeed(ends, s1);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4 : 2) * eulerSpeed(ends, s0 + i * h);
  return sum * h / 3;
}

}  // namespace

std::string_view toString(Interpolation method) {
  static constexpr std::string_view kNames[] = {"euler", "slerp", "nlerp"};
  return kNames[static_cast<int>(method)];
}

QuaternionEnds quaternionEnds(const InterpolationEnds& ends) {
  QuaternionEnds q{fromEuler(ends.sequence, ends.from), fromEuler(ends.sequence, ends.to)};
  if (ends.shortWay && q.a.toVector().dot(q.b.toVector()) < 0.0) {
    q.b = {-q.b.eps, -q.b.eta};
    q.flipped = true;
  }
  return q;
}

Turn turnBetween(const EulerParams& a, const EulerParams& b) {
  const EulerParams d = a.conjugate() * b;
  const double s = d.eps.norm();
  if (s == 0.0) return {Eigen::Vector3d::UnitX(), d.eta > 0.0 ? 0.0 : 2 * kPi};
  // atan2 of the whole vector part keeps the angle accurate near 0, π and 2π.
  return {d.eps / s, 2 * std::atan2(s, d.eta)};
}

bool isDefined(Interpolation method, const InterpolationEnds& ends, double s) {
  return method != Interpolation::Nlerp ||
         chord(quaternionEnds(ends), s).norm() >= kNlerpUndefinedBelow;
}

EulerParams interpolate(Interpolation method, const InterpolationEnds& ends, double s) {
  switch (method) {
    case Interpolation::EulerLinear:
      return fromEuler(ends.sequence, lerp(ends.from, ends.to, s));
    case Interpolation::Slerp: {
      const QuaternionEnds q = quaternionEnds(ends);
      const Turn turn = turnBetween(q.a, q.b);
      return q.a * EulerParams::fromAxisAngle(turn.axis, s * turn.angle);
    }
    case Interpolation::Nlerp: {
      const QuaternionEnds q = quaternionEnds(ends);
      if (!isDefined(method, ends, s)) return q.a;
      return EulerParams::fromVector(chord(q, s).normalized());
    }
  }
  return EulerParams::identity();  // not reached: every method has a case
}

std::optional<double> angularSpeed(Interpolation method, const InterpolationEnds& ends, double s) {
  switch (method) {
    case Interpolation::EulerLinear:
      return eulerSpeed(ends, s);
    case Interpolation::Slerp: {
      const QuaternionEnds q = quaternionEnds(ends);
      return turnBetween(q.a, q.b).angle;
    }
    case Interpolation::Nlerp:
      if (!isDefined(method, ends, s)) return std::nullopt;
      return nlerpSpeed(ends, s);
  }
  return 0.0;  // not reached
}

std::optional<double> pathLength(Interpolation method, const InterpolationEnds& ends, double s0,
                                 double s1, int intervals) {
  switch (method) {
    case Interpolation::EulerLinear:
      return eulerLength(ends, s0, s1, intervals);
    case Interpolation::Slerp: {
      const QuaternionEnds q = quaternionEnds(ends);
      return (s1 - s0) * turnBetween(q.a, q.b).angle;
    }
    case Interpolation::Nlerp: {
      const QuaternionEnds q = quaternionEnds(ends);
      const double nearest = std::clamp(nearestToZero(q), s0, s1);
      if (!isDefined(method, ends, nearest)) return std::nullopt;
      return arcTurn(chord(q, s0).normalized(), chord(q, s1).normalized());
    }
  }
  return 0.0;  // not reached
}

double angleBetween(const EulerParams& a, const EulerParams& b) {
  return (a.conjugate() * b).toAxisAngle().angle;
}

}  // namespace gimbal
