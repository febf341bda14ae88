// The rates lab's lesson steps: why the Euler rates explode near lock while the body turns
// steadily, and which integration went wrong and when. Each answers from the live run.
#include <algorithm>
#include <cmath>

#include "core/kinematics.hpp"
#include "labs/rates/rates_lab.hpp"
#include "labs/rates/rates_panel.hpp"
#include "labs/rates/rates_state.hpp"
#include "labs/state_file.hpp"

namespace gimbal::labs::rates {

namespace {

using namespace gimbal::ui;

// The preset's rates section at time t, shown with the lab's own camera.
void nearLockAt(AppState& s, double t) {
  setUpFromPreset(s, "rates-near-lock");
  s.section<RatesState>().time = t;
}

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

void whyAnswer(const AppState& state, const RatesView& view) {
  const RateSample& x = view.sample();
  const double omega = state.section<RatesState>().omegaDegPerS.norm();
  const double qDot =
      quaternionRate(x.reference, comparisonOf(state.section<RatesState>()).omega).norm();
  wrapped(kAnswer,
          "The body turns at a steady |ω| = %.2f °/s, and |q̇| = |ω|/2 = %.4f /s at every "
          "instant: the quaternion's rates are bounded everywhere.",
          omega, qDot);
  if (x.referenceRates) {
    const Eigen::Vector3d r = rad2deg(1.0) * x.referenceRates->cwiseAbs();
    wrapped(kAnswer, "Now β = %.3f°: |α̇| = %.1f °/s, |γ̇| = %.1f °/s for the same body motion.",
            rad2deg(x.beta()), r[0], r[2]);
  }
  const RatesRun::Series& s = view.run().series();
  const auto peak = std::max_element(
      s.alphaRate.begin(), s.alphaRate.end(),
      [](double a, double b) { return std::isnan(a) || (!std::isnan(b) && a < b); });
  wrapped(kAnswer,
          "The Euler rates solve α̇ a1 + β̇ a2 + γ̇ a3 = ω. As β → 90° the axes a1 and a3 "
          "line up (for Z-Y-X det[a1 a2 a3] = −cos β → 0), so the parts along them grow as "
          "1/cos β: "
          "this run's largest |α̇| is %.0f °/s, at t = %.2f s.",
          *peak, s.t[static_cast<std::size_t>(peak - s.alphaRate.begin())]);
  wrapped(kAnswer,
          "With r = 1 rad/s and γ = 45°, α̇ is 0.71, 40.5, 405 and 4051 rad/s at β = 0°, 89°, "
          "89.9° and 89.99° (the table in the panel, from the core).");
}

void whichAnswer(const AppState& state, const RatesView& view) {
  const RateSample& x = view.sample();
  const RatesRun::Series& s = view.run().series();
  const Approach a = closestApproach(view.run());
  wrapped(kAnswer, "The reference passed %.3f° from lock at t = %.2f s.", a.distanceDeg, a.t);
  const auto wrong =
      std::find_if(s.errEulerDeg.begin(), s.errEulerDeg.end(), [](double e) { return e > 0.1; });
  if (wrong != s.errEulerDeg.end()) {
    wrapped(kAnswer,
            "The Euler-angle RK4 first went more than 0.1° wrong by t = %.2f s, and is off "
            "by %.2f° now: near lock its slopes change faster than a step of h = %.0f ms can "
            "follow.",
            s.t[static_cast<std::size_t>(wrong - s.errEulerDeg.begin())], x.errEulerDeg,
            1000.0 * state.section<RatesState>().stepSeconds);
  } else {
    wrapped(kAnswer, "The Euler-angle RK4 stayed within 0.1° of the reference in this run.");
  }
  wrapped(kAnswer,
          "The quaternion RK4 is off by only %.1e°: q̇ = ½ q ⊗ (ω, 0) is smooth and bounded, "
          "so the same step meets no singularity.",
          x.errRk4Deg);
}

}  // namespace

std::vector<LessonStep> RatesLab::lessonSteps() {
  return {
      {"Rate kinematics", "Rates near lock",
       "The body pitches at a steady 30 °/s through β = 90°. Play it (Space). Why do α̇ and γ̇ "
       "explode near β = 90° while the body turns at a steady rate?",
       [](AppState& s) { nearLockAt(s, 0.9); }, nullptr,
       [](const AppState& s, const LabView& v) { whyAnswer(s, RatesView::of(v)); }, kLockFactor},
      {"Rate kinematics", "Which one went wrong?",
       "Three integrations started together with the same step h. Which one went wrong, and "
       "when?",
       [](AppState& s) { nearLockAt(s, 3.0); }, nullptr,
       [](const AppState& s, const LabView& v) { whichAnswer(s, RatesView::of(v)); }, kErrors},
  };
}

}  // namespace gimbal::labs::rates
