// The attitude-control lab's lesson vocabulary: its readouts of the run (V and dV/dt, how far
// the body turns, η_e at the start and end, when it settles) and the K_d slider of its
// lessons. The steps themselves are assets/lessons/06-control.toml.
#include <cmath>
#include <optional>
#include <string>

#include "core/attitude.hpp"
#include "labs/control/control_lab.hpp"
#include "labs/control/control_panel.hpp"
#include "labs/control/control_run.hpp"
#include "labs/control/control_scene.hpp"
#include "labs/control/control_state.hpp"

namespace gimbal::labs::control {

namespace {

using namespace gimbal::ui;

// Within this many degrees of the law's target a run counts as settled.
constexpr double kSettledDeg = 1.0;

// The first time V is at most `fraction` of V(0); V never increases, so it stays there.
std::optional<double> timeToFall(const ControlRun& run, double fraction) {
  for (std::size_t i = 0; i < run.V.size(); ++i) {
    if (run.V[i] <= fraction * run.V.front()) return run.time[i];
  }
  return std::nullopt;
}

double steepestFall(const ControlRun& run) {
  double steepest = 0.0;
  for (double v : run.Vdot) steepest = std::min(steepest, v);
  return steepest;
}

// The lesson's K_d slider (K_d = D·1); returns whether it moved.
bool dampingSlider(ControlState& s) {
  double kd = s.kd[0];
  const double min = 0.05, max = 5.0;
  if (!ImGui::SliderScalar(ui::placeSlider("K_d", 300 * uiUnit()).label.c_str(),
                           ImGuiDataType_Double, &kd, &min, &max, "%.2f",
                           ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic)) {
    return false;
  }
  s.kdPerAxis = false;
  s.kd.fill(kd);
  return true;
}

}  // namespace

std::vector<Readout> ControlLab::readouts() const {
  // A readout of the run of the state's settings under its own law.
  const auto of = [this](const char* name, const char* unit, const char* meaning, Readouts drawnAs,
                         std::function<ReadoutValue(const ControlRun&)> f) {
    return Readout{name, unit, meaning, drawnAs, [this, f](const AppState& state) {
                     const ControlState& s = state.section<ControlState>();
                     return f(*run(s, s.law));
                   }};
  };
  const auto orUndefined = [](const std::optional<double>& t) { return t ? *t : kUndefined; };
  // dV/dt's terms at the time shown (core lyapunovTerms).
  const auto termsNow = [this](const AppState& state) {
    const ControlState& s = state.section<ControlState>();
    const ControlRun& r = *run(s, s.law);
    return lyapunovTerms(bodyOf(s), r.controller, r.sample(r.indexAt(s.time)).state);
  };
  using R = const ControlRun&;
  return {
      {"potential_rate", "", "dV/dt's potential part now, 2k[ε_eᵀ dε_e/dt + (η_e − s) dη_e/dt]", 0,
       [termsNow](const AppState& s) { return termsNow(s).potentialRate; }},
      {"stiffness_work", "", "ωᵀ of u's stiffness part now, −k·s·ωᵀε_e, which cancels it", 0,
       [termsNow](const AppState& s) { return termsNow(s).stiffnessWork; }},
      {"v_dot_now", "", "dV/dt now, what is left: −ωᵀK_dω", 0,
       [termsNow](const AppState& s) { return termsNow(s).total(); }},
      {"law", "", "the control law, as the state file names it", 0,
       [](const AppState& s) { return std::string(lawName(s.section<ControlState>().law)); }},
      {"law_is_plain", "", "1 for the plain law u = −K_d ω − k ε_e, 0 for sign(η_e)", 0,
       [](const AppState& s) {
         return s.section<ControlState>().law == ControlLaw::Plain ? 1.0 : 0.0;
       }},
      {"k", "", "the gain k", 0, [](const AppState& s) { return s.section<ControlState>().k; }},
      {"v_top", "", "4k: V's potential at η_e = −1, the top of the hill", 0,
       [](const AppState& s) { return 4.0 * s.section<ControlState>().k; }},
      {"kd", "", "K_d's first diagonal entry (K_d = K_d·1 unless per axis)", 0,
       [](const AppState& s) { return s.section<ControlState>().kd[0]; }},
      {"duration", "s", "the run's length", 0,
       [](const AppState& s) { return s.section<ControlState>().duration; }},
      of("v_start", "", "V at t = 0", 0, [](R r) { return r.V.front(); }),
      of("v_end", "", "V at the end of the run", 0, [](R r) { return r.V.back(); }),
      of("v_largest_rise", "", "V's largest rise in one step (never above rounding)", 0,
         [](R r) { return r.result.maxLyapunovIncrease; }),
      of("steepest_v_dot", "", "dV/dt at its steepest: the least −ωᵀK_dω of the run", 0,
         [](R r) { return steepestFall(r); }),
      of("v_one_percent_time", "s", "when V first falls to 1% of V(0) (undefined: not in the run)",
         0, [orUndefined](R r) { return orUndefined(timeToFall(r, 0.01)); }),
      of("settled_time", "s", "from when the body stays within 1° of the target (undefined: never)",
         0, [orUndefined](R r) { return orUndefined(r.settledFrom(kSettledDeg)); }),
      of("error_start", "°", "the attitude error at t = 0", 0,
         [](R r) { return errorDegrees(r.sample(0)); }),
      of("turned_end", "°", "how far the body turns over the whole run, ∫|ω| dt", kWholeTurn,
         [](R r) { return r.turnedDeg.back(); }),
      {"to_go", "°", "the turn still to go at the time shown", kWholeTurn,
       [this](const AppState& state) {
         const ControlState& s = state.section<ControlState>();
         const std::shared_ptr<const ControlRun> r = run(s, s.law);
         return r->toGoDeg[r->indexAt(s.time)];
       }},
      of("eta_start", "", "η_e at t = 0", 0, [](R r) { return r.eta.front(); }),
      of("eta_end", "", "η_e at the end of the run", kWholeTurn, [](R r) { return r.eta.back(); }),
  };
}

std::vector<LessonActivity> ControlLab::lessonActivities() {
  return {{"kd-slider", "a slider for K_d (K_d = D·1)", nullptr,
           [](AppState& s) { return dampingSlider(s.section<ControlState>()); }}};
}

}  // namespace gimbal::labs::control
