// The gunner lab's lesson steps: 25° against 80°, the zenith, and try-to-aim. Each sets up
// the scene, asks the lecture's question and answers it from the live model.
#include <algorithm>
#include <cmath>

#include "core/euler.hpp"
#include "core/mount.hpp"
#include "labs/gunner/gunner_lab.hpp"
#include "labs/gunner/gunner_panel.hpp"
#include "labs/gunner/gunner_state.hpp"

namespace gimbal::labs::gunner {

namespace {

using namespace gimbal::ui;

void gunnerAt(AppState& s, double elevation) {
  s.lab = GunnerLab::kName;
  s.camera.reset();
  s.section<GunnerState>().azimuthDeg = 135.0;
  s.section<GunnerState>().elevationDeg = elevation;
}

void rateAnswer(const GunnerState& s, double sideways) {
  const double e = s.elevationDeg;
  const double factor = GunnerMount{0.0, deg2rad(e)}.azimuthRateFactor();
  const double at25 = GunnerMount{0.0, deg2rad(25.0)}.azimuthRateFactor();
  const double at80 = GunnerMount{0.0, deg2rad(80.0)}.azimuthRateFactor();
  if (std::isfinite(factor)) {
    wrapped(kAnswer,
            "Now, at e = %.1f°: following %.0f°/s of sideways motion takes %.1f°/s of ring "
            "(×%.2f = 1/cos e).",
            e, sideways, sideways * factor, factor);
  } else {
    wrapped(kAnswer, "Now, at e = %.1f°: no ring rate follows sideways motion.", e);
  }
  wrapped(kAnswer,
          "At 25°: %.1f°/s (×%.2f). At 80°: %.1f°/s (×%.2f). 25° is easier: near the "
          "zenith the ring must race for small sideways aim changes.",
          sideways * at25, at25, sideways * at80, at80);
}

void zenithAnswer(const GunnerState& s) {
  const GunnerMount m{deg2rad(s.azimuthDeg), deg2rad(s.elevationDeg)};
  const Eigen::Vector2d sigma = m.singularValues();
  wrapped(kAnswer,
          "Effective DOF = %d at e = %.1f°: the singular values of J are %.3f "
          "and %.3f (1 and cos e).",
          m.effectiveDof(), s.elevationDeg, sigma[0], printable(sigma[1], 3));
  if (m.effectiveDof() < 2) {
    wrapped(kAnswer,
            "Turning the ring only spins the gun about its own line of sight; "
            "the direction across the azimuth plane is lost.");
  }
}

bool aimControls(GunnerLab& lab, AppState& state) {
  AimExercise& x = lab.exercise;
  const GunnerState& s = state.section<GunnerState>();
  bool changed = false;
  bool settings = false;
  const auto slider = [&](const char* label, double& v, double min, double max,
                          const char* format) {
    ImGui::SetNextItemWidth(220 * uiUnit());
    settings |= ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &min, &max, format,
                                    ImGuiSliderFlags_AlwaysClamp);
  };
  slider("ring rate limit", x.settings.ringRateLimitDegPerS, 10.0, 360.0, "%.0f°/s");
  slider("highest pass", x.settings.passElevationDeg, 30.0, 90.0, "%.1f°");
  // A pass that has not started yet moves to its new start.
  if (settings && x.set() && x.time() == 0.0) x.setUp(state.section<GunnerState>());
  changed |= settings;
  const char* play = x.running() ? "pause (Space)"
                     : x.ready() ? "start pass (Space)"
                                 : "new pass (T)";
  if (ImGui::Button(play)) {
    if (x.ready()) {
      lab.setPlaying(state, !x.running());
    } else {
      x.setUp(state.section<GunnerState>());
    }
    changed = true;
  }
  ImGui::SameLine();
  changed |= ImGui::Checkbox("auto-gunner (A)", &lab.autoGunner);

  if (!x.set()) return changed;
  const double required = x.requiredAzimuthRate(x.time());
  ImGui::Text("t = %.1f s of %.0f s   target: a = %.1f°, e = %.1f°", x.time(),
              x.settings.crossingSeconds, s.target.azimuthDeg, s.target.elevationDeg);
  if (std::isfinite(required)) {
    const bool over = std::abs(required) > x.settings.ringRateLimitDegPerS;
    ImGui::TextColored(over ? kFail : ImVec4(1, 1, 1, 1),
                       "required azimuth rate: %.1f°/s (limit %.0f°/s)", std::abs(required),
                       x.settings.ringRateLimitDegPerS);
  } else {
    ImGui::TextColored(kFail, "required azimuth rate: unbounded (a 180° jump at the zenith)");
  }
  ImGui::Text("ring rate: %.1f°/s   gun off target by %.1f°", std::abs(x.ringRateDegPerS()),
              x.errorDeg());
  if (x.finished()) {
    ImGui::TextColored(kDim, "the pass is over: T or the button for another");
  } else if (x.lost()) {
    ImGui::TextColored(kFail, "LOST: off by more than %.0f°", x.settings.lostErrorDeg);
  } else if (x.errorDeg() <= kOnTargetDeg) {
    ImGui::TextColored(kAnswer, "on target");
  }
  if (x.everLost()) {
    ImGui::TextColored(kDim, "lost for %.1f s in total, first at e = %.1f° (t = %.1f s)",
                       x.lostSeconds(), x.firstLostElevationDeg(), x.firstLostTime());
  }
  return changed;
}

void aimAnswer(const AimExercise& x) {
  const double limit = x.settings.ringRateLimitDegPerS;
  const double over = x.overLimitElevationDeg();
  const bool overhead = x.lateralOffset() == 0.0;
  wrapped(kAnswer,
          "Along the path (altitude 1, x = −L + v·t, sideways offset y) the azimuth is "
          "atan2(y, x) and tan e = 1/√(x² + y²), so the ring must turn at v·y/(x² + y²) = "
          "v·y·tan²e: here v = %.3f and y = %.3f, in altitudes (per second).",
          x.speed(), x.lateralOffset());
  if (overhead) {
    wrapped(kAnswer,
            "Straight overhead y = 0: the ring need not turn at all until the zenith, where the "
            "azimuth jumps by 180° in no time. No rate limit follows that.");
  } else if (std::isnan(over)) {
    wrapped(kAnswer,
            "This pass never needs more than %.0f°/s of ring (its peak, v/y, is %.0f°/s): "
            "it can be tracked.",
            limit, rad2deg(x.speed() / x.lateralOffset()));
    return;
  } else {
    wrapped(kAnswer,
            "The rate first exceeds the ring's %.0f°/s at e = %.1f° (where tan²e = limit / "
            "(v·y)) and peaks at v/y = %.0f°/s at the top of the pass, %.1f°.",
            limit, over, rad2deg(x.speed() / x.lateralOffset()), x.settings.passElevationDeg);
  }
  const double lost = x.perfectGunnerLossElevationDeg();
  if (std::isnan(lost)) {
    wrapped(kAnswer, "A perfect gunner limited to %.0f°/s never falls more than %.0f° behind.",
            limit, x.settings.lostErrorDeg);
  } else {
    wrapped(kAnswer,
            "A perfect gunner, turning the ring at %.0f°/s from there on, loses the target "
            "(off by more than %.0f°) only at e = %.1f°: past %.1f° the gun falls behind "
            "gradually, and near the zenith an azimuth lag Δa is only about Δa·cos e on the sky, "
            "so the ring is far behind before the aim is %.0f° off.",
            limit, x.settings.lostErrorDeg, lost, over, x.settings.lostErrorDeg);
  }
  if (x.everLost()) {
    wrapped(kAnswer, "Your pass: lost for %.1f s in total, first at e = %.1f°.", x.lostSeconds(),
            x.firstLostElevationDeg());
  }
}

}  // namespace

std::vector<LessonStep> GunnerLab::lessonSteps() {
  return {
      {"Gunner's mount", "25° or 80°?",
       "The enemy sits on your line of sight and slides sideways across it at 10°/s. How fast "
       "must the ring turn to follow it at 25° elevation? Press 2 (80°) and compare. Where is "
       "targeting easier?",
       [this](AppState& s) {
         gunnerAt(s, 25.0);
         startSlide(s);
       },
       nullptr,
       [this](const AppState& s, const LabView&) {
         rateAnswer(s.section<GunnerState>(), slide_.speedDegPerS);
       },
       kRateFactor},
      {"Gunner's mount", "Straight up",
       "The gun points at the zenith. How many directions can the aim still move in: how many "
       "effective DOF are there?",
       [](AppState& s) { gunnerAt(s, 90.0); }, nullptr,
       [](const AppState& s, const LabView&) { zenithAnswer(s.section<GunnerState>()); },
       kDofReadout},
      {"Gunner's mount", "Try to aim",
       "A plane will cross the sky, nearly overhead. Start the pass (Space), then keep the gun "
       "on it with the arrow keys (tap for fine aim, hold for the full rate), or drag on the "
       "sky. Where do you lose it, and why?",
       [this](AppState& s) {
         gunnerAt(s, 15.0);
         exercise.setUp(s.section<GunnerState>());
       },
       [this](AppState& s) { return aimControls(*this, s); },
       [this](const AppState&, const LabView&) { aimAnswer(exercise); }},
  };
}

}  // namespace gimbal::labs::gunner
