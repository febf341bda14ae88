#include "core/rate_comparison.hpp"

#include <cmath>

#include "core/kinematics.hpp"

namespace gimbal {
namespace {

// Classic RK4 on the Euler-rate equations. None when a stage lands on the lock: there the
// rates do not exist, and a guess would put NaN or a made-up turn into the angles.
std::optional<Eigen::Vector3d> eulerRk4Step(const EulerSequence& seq, const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& omega, double h) {
  // The stages evaluate the rates at a, a + h/2·k1, a + h/2·k2 and a + h·k3.
  constexpr double kOffset[4] = {0.0, 0.5, 0.5, 1.0};
  Eigen::Vector3d k[4];
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d x = i == 0 ? a : Eigen::Vector3d(a + kOffset[i] * h * k[i - 1]);
    const EulerRates r = eulerRates(seq, x, omega);
    if (r.singular) return std::nullopt;
    k[i] = r.rates;
  }
  return Eigen::Vector3d(a + h / 6 * (k[0] + 2 * k[1] + 2 * k[2] + k[3]));
}

// Classic RK4 on the axis–angle rates, the axis renormalised after the step; none when a
// stage lands on sin(φ/2) = 0.
std::optional<Eigen::Vector4d> axisAngleRk4Step(const Eigen::Vector4d& x,
                                                const Eigen::Vector3d& omega, double h) {
  constexpr double kOffset[4] = {0.0, 0.5, 0.5, 1.0};
  Eigen::Vector4d k[4];
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector4d y = i == 0 ? x : Eigen::Vector4d(x + kOffset[i] * h * k[i - 1]);
    const AxisAngleRates r = axisAngleRates(y.head<3>(), y[3], omega);
    if (r.singular) return std::nullopt;
    k[i] << r.axisRate, r.angleRate;
  }
  Eigen::Vector4d next = x + h / 6 * (k[0] + 2 * k[1] + 2 * k[2] + k[3]);
  next.head<3>().normalize();
  return next;
}

double angleBetweenDeg(const EulerParams& q, const EulerParams& reference) {
  return rad2deg(errorQuaternion(q, reference).toAxisAngle().angle);
}

}  // namespace

RateStepper::RateStepper(const RateComparison& settings)
    : settings_(settings),
      reference_(fromEuler(settings.sequence, settings.startAngles)),
      rk4_(reference_),
      euler_(settings.startAngles),
      axis_(reference_.toAxisAngle().axis),
      angle_(reference_.toAxisAngle().angle) {}

void RateStepper::step() {
  const Eigen::Vector3d& w = settings_.omega;
  const double h = settings_.step;
  reference_ = integrateExact(reference_, w, h);
  rk4_ = integrateRK4(rk4_, w, h);
  ++n_;
  if (!eulerFailedAt_) {
    if (const auto next = eulerRk4Step(settings_.sequence, euler_, w, h)) {
      euler_ = *next;
    } else {
      eulerFailedAt_ = n_;
    }
  }
  if (!axisAngleFailedAt_) {
    Eigen::Vector4d x;
    x << axis_, angle_;
    if (const auto next = axisAngleRk4Step(x, w, h)) {
      axis_ = next->head<3>();
      angle_ = (*next)[3];
    } else {
      axisAngleFailedAt_ = n_;
    }
  }
}

void RateStepper::advanceTo(long n) {
  if (n < n_) *this = RateStepper(settings_);
  while (n_ < n) step();
}

RateSample RateStepper::sample() const {
  RateSample s;
  s.step = n_;
  s.t = n_ * settings_.step;
  s.reference = reference_;
  s.rk4 = rk4_;
  s.eulerIntegrated = euler_;
  s.eulerFailedAt = eulerFailedAt_;
  s.axisIntegrated = axis_;
  s.angleIntegrated = angle_;
  s.axisAngleFailedAt = axisAngleFailedAt_;
  s.referenceEuler = toEuler(reference_, settings_.sequence);
  if (!s.referenceEuler.gimbalLock) {
    const EulerRates r = eulerRates(settings_.sequence, s.referenceEuler.angles, settings_.omega);
    if (!r.singular) s.referenceRates = r.rates;
  }
  s.errRk4Deg = angleBetweenDeg(rk4_, reference_);
  s.errEulerDeg = angleBetweenDeg(fromEuler(settings_.sequence, euler_), reference_);
  s.errAxisAngleDeg = angleBetweenDeg(EulerParams::fromAxisAngle(axis_, angle_), reference_);
  return s;
}

bool RateSample::finite() const {
  return std::isfinite(t) && reference.toVector().allFinite() && rk4.toVector().allFinite() &&
         eulerIntegrated.allFinite() && referenceEuler.angles.allFinite() &&
         (!referenceRates || referenceRates->allFinite()) && std::isfinite(errRk4Deg) &&
         std::isfinite(errEulerDeg) && axisIntegrated.allFinite() &&
         std::isfinite(angleIntegrated) && std::isfinite(errAxisAngleDeg);
}

RateSample simulateRatesTo(const RateComparison& settings, long n) {
  RateStepper stepper(settings);
  stepper.advanceTo(n);
  return stepper.sample();
}

long stepNearest(const RateComparison& settings, double t) {
  return t <= 0.0 ? 0 : std::lround(t / settings.step);
}

std::array<AlphaRateRow, 4> lessonAlphaRateTable() {
  const EulerSequence zyx{{2, 1, 0}, true};
  const Eigen::Vector3d omega(0, 0, 1);
  std::array<AlphaRateRow, 4> rows{{{0.0, 0.0}, {89.0, 0.0}, {89.9, 0.0}, {89.99, 0.0}}};
  for (AlphaRateRow& row : rows) {
    // α does not enter the rates; here α̇ = r·cos γ / cos β.
    row.alphaDot = eulerRates(zyx, {0.0, deg2rad(row.betaDeg), deg2rad(45.0)}, omega).rates[0];
  }
  return rows;
}

}  // namespace gimbal
