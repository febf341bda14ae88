// The rates lab's lesson vocabulary: its readouts (the body's steady rate against the Euler
// rates near lock, the lock factor, the integrations' errors). The steps themselves are
// assets/lessons/05-rates.toml.
#include <algorithm>
#include <cmath>

#include "core/gimbal_model.hpp"
#include "core/kinematics.hpp"
#include "labs/rates/rates_lab.hpp"
#include "labs/rates/rates_panel.hpp"
#include "labs/rates/rates_state.hpp"

namespace gimbal::labs::rates {

namespace {

using namespace gimbal::ui;

// The run's closest approach to lock: its distance and time.
struct Approach {
  double distanceDeg = INFINITY;
  double t = 0.0;
};
Approach closestApproach(const RatesRun& run) {
  const RatesRun::Series& s = run.series();
  Approach a;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.lockDistanceDeg[i] < a.distanceDeg) a = {s.lockDistanceDeg[i], s.t[i]};
  }
  return a;
}

}  // namespace

std::vector<Readout> RatesLab::readouts() const {
  // A readout of the state's run and its sample at the state's time.
  const auto of =
      [this](const char* name, const char* unit, const char* meaning, Readouts drawnAs,
             std::function<ReadoutValue(const RatesState&, const RatesRun&, const RateSample&)> f) {
        return Readout{name, unit, meaning, drawnAs, [this, f](const AppState& state) {
                         const RatesState& s = state.section<RatesState>();
                         const std::shared_ptr<const RatesRun> run = runOf(s);
                         return f(s, *run, run->sampleAt(s.time));
                       }};
      };
  using S = const RatesState&;
  using R = const RatesRun&;
  using X = const RateSample&;
  const auto eulerRate = [](X x, int i) {
    return x.referenceRates ? rad2deg(std::abs((*x.referenceRates)[i])) : kUndefined;
  };
  return {
      of("time", "s", "the time shown", 0, [](S, R, X x) { return x.t; }),
      of("step_ms", "ms", "the integrations' step h", 0,
         [](S s, R, X) { return 1000.0 * s.stepSeconds; }),
      of("omega_norm", "°/s", "the body's steady rate |ω|", 0,
         [](S s, R, X) { return s.omegaDegPerS.norm(); }),
      of("q_dot_norm", "1/s", "|q̇| = |ω|/2 of the reference quaternion", 0,
         [](S s, R, X x) { return quaternionRate(x.reference, comparisonOf(s).omega).norm(); }),
      of("beta", "°", "the reference's middle angle β", 0,
         [](S, R, X x) { return rad2deg(x.beta()); }),
      of("lock_distance", "°", "how far the reference is from the lock", 0,
         [](S, R, X x) { return rad2deg(x.referenceEuler.distanceToLock); }),
      of("lock_factor", "", "the factor the Euler rates carry, 1/cos β (1/sin β for proper Euler)",
         kLockFactor,
         [](S, R, X x) {
           const double d = x.referenceEuler.distanceToLock;
           return d > 0.0 ? 1.0 / std::sin(d) : INFINITY;
         }),
      of("axes_det", "", "det[a1 a2 a3] of the gimbal axes at the reference: −cos β for Z-Y-X", 0,
         [](S s, R, X x) {
           return GimbalModel::of(s.sequence, rad2deg(1.0) * x.referenceEuler.angles, false)
               .axes.det;
         }),
      of("alpha_rate", "°/s", "|α̇| of the reference (undefined at the lock)", 0,
         [eulerRate](S, R, X x) { return eulerRate(x, 0); }),
      of("gamma_rate", "°/s", "|γ̇| of the reference (undefined at the lock)", 0,
         [eulerRate](S, R, X x) { return eulerRate(x, 2); }),
      of("peak_alpha_rate", "°/s", "the run's largest |α̇|", 0,
         [](S, R run, X) {
           const RatesRun::Series& s = run.series();
           double peak = 0.0;
           for (double a : s.alphaRate) peak = std::isnan(a) ? peak : std::max(peak, a);
           return peak;
         }),
      of("peak_alpha_rate_time", "s", "when the run's |α̇| is largest", 0,
         [](S, R run, X) {
           const RatesRun::Series& s = run.series();
           const auto peak = std::max_element(
               s.alphaRate.begin(), s.alphaRate.end(),
               [](double a, double b) { return std::isnan(a) || (!std::isnan(b) && a < b); });
           return s.t[static_cast<std::size_t>(peak - s.alphaRate.begin())];
         }),
      {"alpha_rate_table", "rad/s", "α̇ for r = 1 rad/s, γ = 45° at β = 0°, 89°, 89.9°, 89.99°",
       kLockFactor,
       [](const AppState&) {
         const auto table = lessonAlphaRateTable();
         Eigen::VectorXd v(static_cast<Eigen::Index>(table.size()));
         for (std::size_t i = 0; i < table.size(); ++i) {
           v[static_cast<Eigen::Index>(i)] = table[i].alphaDot;
         }
         return Eigen::MatrixXd(v);
       }},
      of("closest_lock_distance", "°", "the reference's closest approach to the lock", 0,
         [](S, R run, X) { return closestApproach(run).distanceDeg; }),
      of("closest_lock_time", "s", "when it is closest", 0,
         [](S, R run, X) { return closestApproach(run).t; }),
      of("euler_wrong_time", "s",
         "when the Euler-angle RK4 first goes more than 0.1° wrong (undefined: never)", kErrors,
         [](S, R run, X) {
           const RatesRun::Series& s = run.series();
           const auto wrong = std::find_if(s.errEulerDeg.begin(), s.errEulerDeg.end(),
                                           [](double e) { return e > 0.1; });
           return wrong == s.errEulerDeg.end()
                      ? kUndefined
                      : s.t[static_cast<std::size_t>(wrong - s.errEulerDeg.begin())];
         }),
      of("euler_error", "°", "how far the Euler-angle RK4 is off now", kErrors,
         [](S, R, X x) { return x.errEulerDeg; }),
      of("quaternion_error", "°", "how far the quaternion RK4 is off now", kErrors,
         [](S, R, X x) { return x.errRk4Deg; }),
      of("rate_matrix_det", "", "det E of the rate matrix at the reference: −cos β for Z-Y-X", 0,
         [](S s, R, X x) { return rateMatrix(s.sequence, x.referenceEuler.angles).determinant(); }),
      of("axis_angle_error", "°", "how far the axis-angle RK4 is off now", kErrors,
         [](S, R, X x) { return x.errAxisAngleDeg; }),
      of("axis_angle_stop_time", "s",
         "when the axis-angle RK4 stopped at φ = 0 (undefined: it did not)", kErrors,
         [](S s, R, X x) {
           return x.axisAngleFailedAt ? static_cast<double>(*x.axisAngleFailedAt) * s.stepSeconds
                                      : kUndefined;
         }),
  };
}

}  // namespace gimbal::labs::rates
