// The attitude-control lab's lesson steps: V never increases, yet the body unwinds; how
// far each law turns from 350°; and a small K_d. Each sets up the scene, asks its question
// and answers it from the live runs.
#include <cmath>
#include <cstdio>
#include <string>

#include "labs/control/control_lab.hpp"
#include "labs/control/control_panel.hpp"
#include "labs/control/control_scene.hpp"
#include "labs/control/control_state.hpp"

namespace gimbal::labs::control {

namespace {

using namespace gimbal::ui;

// Within this many degrees of the law's target a run counts as settled.
constexpr double kSettledDeg = 1.0;

// §5's example (the state's defaults), shown from the start.
ControlState& exampleAt(AppState& s) {
  s.lab = ControlLab::kName;
  s.camera.reset();
  s.section<ControlState>() = ControlState{};
  return s.section<ControlState>();
}

// "12.3 s", or "not within the run".
std::string timeText(const std::optional<double>& t) {
  if (!t) return "not within the run";
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", *t);
  return text;
}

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

void lyapunovAnswer(const ControlModel& m) {
  const ControlRun& run = *m.run;
  wrapped(kAnswer,
          "V falls from %.3f to %.5f and never rises (its largest rise in one step: %.2g), yet "
          "the body turns %.1f° to undo an error of %.1f°.",
          run.V.front(), run.V.back(), run.result.maxLyapunovIncrease, run.turnedDeg.back(),
          errorDegrees(run.sample(0)));
  wrapped(kAnswer,
          "LaSalle: dV/dt = 0 where ω = 0, but a moment at rest is not enough (at t = 0 the "
          "body is at rest and u is not 0). A motion that stays where dV/dt = 0 has ω = 0 "
          "throughout, so ω̇ = 0, so u = 0, so ε_e = 0: η_e → ±1. Both are the desired "
          "attitude (φ = 0 or 360°), but V's potential k[ε_eᵀε_e + (η_e − 1)²] is 0 at "
          "η_e = +1 and 4k at η_e = −1.");
  if (run.law == ControlLaw::Plain) {
    wrapped(kAnswer,
            "Starting at η_e = %.3f, V(0) = %.3f is near that top (4k = %.1f): V only goes "
            "down by taking η_e to +1, the long way round.",
            run.eta.front(), run.V.front(), 4 * m.state.k);
  } else {
    wrapped(kAnswer,
            "With sign(η_e), V measures the error to η_e = sign(η_e) instead: V(0) = %.4f, "
            "and η_e settles at %.3f.",
            run.V.front(), run.eta.back());
  }
}

void turnAnswer(const ControlLab& lab, const ControlState& s) {
  const std::shared_ptr<const ControlRun> plain = lab.run(s, ControlLaw::Plain);
  const std::shared_ptr<const ControlRun> sign = lab.run(s, ControlLaw::SignEta);
  wrapped(kAnswer,
          "By the end of the %.0f s run (the integral of |ω|) the plain law turns the body %.1f°, "
          "sign(η_e) %.1f°.",
          s.duration, plain->turnedDeg.back(), sign->turnedDeg.back());
  wrapped(kAnswer,
          "350° one way is %.1f° the other. The plain law drives η_e from %.3f through 0 to "
          "%.3f: all the way round. sign(η_e) drives it to %.3f: the same attitude, the short "
          "way.",
          errorDegrees(plain->sample(0)), plain->eta.front(), plain->eta.back(), sign->eta.back());
}

void dampingLine(const char* what, const ControlState& s, const ControlRun& run) {
  wrapped(kAnswer,
          "%s K_d = %.2f: dV/dt, never above 0, falls to %.4f at its steepest; V at 1%% of V(0) "
          "at %s; within %.0f° from %s.",
          what, s.kd[0], steepestFall(run), timeText(timeToFall(run, 0.01)).c_str(), kSettledDeg,
          timeText(run.settledFrom(kSettledDeg)).c_str());
}

void dampingAnswer(const ControlLab& lab, const ControlState& s) {
  ControlState reference = s;
  reference.kdPerAxis = false;
  reference.kd.fill(ControlState{}.kd[0]);
  dampingLine("Now", s, *lab.run(s, s.law));
  dampingLine("Default", reference, *lab.run(reference, s.law));
  wrapped(kAnswer,
          "dV/dt = −ωᵀK_dω: a small K_d drains V slowly, in shallow steps, while the body "
          "swings past the target and back; it settles far later. (A very large K_d is slow "
          "too: the body creeps.)");
}

// The lesson's K_d slider (K_d = D·1); returns whether it moved.
bool dampingSlider(ControlState& s) {
  double kd = s.kd[0];
  const double min = 0.05, max = 5.0;
  ImGui::SetNextItemWidth(300 * uiUnit());
  if (!ImGui::SliderScalar("K_d", ImGuiDataType_Double, &kd, &min, &max, "%.2f",
                           ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic)) {
    return false;
  }
  s.kdPerAxis = false;
  s.kd.fill(kd);
  return true;
}

}  // namespace

std::vector<LessonStep> ControlLab::lessonSteps() {
  return {
      {"Attitude control", "V never increases",
       "The plain law u = −K_d ω − k ε_e makes dV/dt = −ωᵀK_dω ≤ 0: V never increases. Why does "
       "that not prove the body takes the short way?",
       [](AppState& s) { exampleAt(s).time = 16.0; }, nullptr,
       [](const AppState&, const LabView& v) { lyapunovAnswer(ControlView::of(v)); }},
      {"Attitude control", "350° about z",
       "The body starts 350° about z from the desired attitude. How far does the plain law turn "
       "it? And with sign(η_e)? Press Space to play; the orange ghost is the other law.",
       [](AppState& s) { exampleAt(s).compare = true; }, nullptr,
       [this](const AppState& s, const LabView&) { turnAnswer(*this, s.section<ControlState>()); },
       kWholeTurn},
      {"Attitude control", "A small K_d",
       "K_d is small here (0.3; the default is 2). What happens to dV/dt, and to the time to "
       "settle? The slider below changes K_d.",
       [](AppState& s) {
         ControlState& c = exampleAt(s);
         c.law = ControlLaw::SignEta;
         c.kd.fill(0.3);
         c.duration = 60.0;
       },
       [](AppState& s) { return dampingSlider(s.section<ControlState>()); },
       [this](const AppState& s, const LabView&) {
         dampingAnswer(*this, s.section<ControlState>());
       }},
  };
}

}  // namespace gimbal::labs::control
