// The gunner lab's lesson vocabulary: its readouts (the mount's DOF, singular values and
// rate factor; the try-to-aim pass) and the activities its lesson steps start (the sliding
// target, the pass). The steps themselves are assets/lessons/01-gunner.toml.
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

bool aimControls(GunnerLab& lab, AppState& state) {
  AimExercise& x = lab.exercise;
  const GunnerState& s = state.section<GunnerState>();
  bool changed = false;
  bool settings = false;
  const auto slider = [&](const char* label, double& v, double min, double max,
                          const char* format) {
    settings |= ImGui::SliderScalar(ui::placeSlider(label, 220 * uiUnit()).label.c_str(),
                                    ImGuiDataType_Double, &v, &min, &max, format,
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
  if (ui::button(play)) {
    if (x.ready()) {
      lab.setPlaying(state, !x.running());
    } else {
      x.setUp(state.section<GunnerState>());
    }
    changed = true;
  }
  ui::sameLineIfFits(ui::radioButtonWidth("auto-gunner (A)"));
  changed |= ui::checkbox("auto-gunner (A)", lab.autoGunner);

  if (!x.set()) return changed;
  const double required = x.requiredAzimuthRate(x.time());
  wrapped("t = %.1f s of %.0f s   target: a = %.1f°, e = %.1f°", x.time(),
          x.settings.crossingSeconds, s.target.azimuthDeg, s.target.elevationDeg);
  if (std::isfinite(required)) {
    const bool over = std::abs(required) > x.settings.ringRateLimitDegPerS;
    wrapped(over ? kFail : ImVec4(1, 1, 1, 1), "required azimuth rate: %.1f°/s (limit %.0f°/s)",
            std::abs(required), x.settings.ringRateLimitDegPerS);
  } else {
    wrapped(kFail, "required azimuth rate: unbounded (a 180° jump at the zenith)");
  }
  wrapped("ring rate: %.1f°/s   gun off target by %.1f°", std::abs(x.ringRateDegPerS()),
          x.errorDeg());
  if (x.finished()) {
    wrapped(kDim, "the pass is over: T or the button for another");
  } else if (x.lost()) {
    wrapped(kFail, "LOST: off by more than %.0f°", x.settings.lostErrorDeg);
  } else if (x.errorDeg() <= kOnTargetDeg) {
    wrapped(kAnswer, "on target");
  }
  if (x.everLost()) {
    wrapped(kDim, "lost for %.1f s in total, first at e = %.1f° (t = %.1f s)", x.lostSeconds(),
            x.firstLostElevationDeg(), x.firstLostTime());
  }
  return changed;
}

}  // namespace

std::vector<Readout> GunnerLab::readouts() const {
  const auto mount = [](const AppState& s) { return mountOf(s.section<GunnerState>()); };
  const auto pass = [this](double value) { return exercise.set() ? value : kUndefined; };
  return {
      {"azimuth", "°", "the gun's azimuth a", 0,
       [](const AppState& s) { return s.section<GunnerState>().azimuthDeg; }},
      {"elevation", "°", "the gun's elevation e", 0,
       [](const AppState& s) { return s.section<GunnerState>().elevationDeg; }},
      {"effective_dof", "", "the directions the aim can still move in: the rank of J", kDofReadout,
       [mount](const AppState& s) { return double(mount(s).effectiveDof()); }},
      {"sigma1", "", "J's larger singular value (1)", kRateFactor,
       [mount](const AppState& s) { return mount(s).singularValues()[0]; }},
      {"sigma2", "", "J's smaller singular value, cos e", kRateFactor,
       [mount](const AppState& s) { return mount(s).singularValues()[1]; }},
      {"ring_rate_factor", "", "the ring rate per sideways aim rate, 1/cos e (∞ at the zenith)",
       kRateFactor, [mount](const AppState& s) { return mount(s).azimuthRateFactor(); }},
      {"targeting_ease", "%", "the targeting ease, 100 cos e", kRateFactor,
       [mount](const AppState& s) { return 100.0 * mount(s).singularValues()[1]; }},
      {"slide_speed", "°/s", "how fast the first lesson's target slides across the sight", 0,
       [this](const AppState&) { return slide_.speedDegPerS; }},
      {"slide_ring_rate", "°/s", "the ring rate that follows the slide: its speed / cos e",
       kRateFactor,
       [this, mount](const AppState& s) {
         return slide_.speedDegPerS * mount(s).azimuthRateFactor();
       }},
      {"pass_speed", "altitudes/s", "the pass's speed v (undefined until a pass is set up)", 0,
       [pass, this](const AppState&) { return pass(exercise.speed()); }},
      {"pass_offset", "altitudes", "the pass's sideways offset y", 0,
       [pass, this](const AppState&) { return pass(exercise.lateralOffset()); }},
      {"pass_top", "°", "the highest elevation of the pass", 0,
       [this](const AppState&) { return exercise.settings.passElevationDeg; }},
      {"ring_rate_limit", "°/s", "the most the ring can turn", 0,
       [this](const AppState&) { return exercise.settings.ringRateLimitDegPerS; }},
      {"lost_error", "°", "off by more than this, the target is lost", 0,
       [this](const AppState&) { return exercise.settings.lostErrorDeg; }},
      {"peak_ring_rate", "°/s",
       "the ring rate the pass needs at its top, v/y (∞ straight overhead)", 0,
       [pass, this](const AppState&) {
         return pass(rad2deg(exercise.speed() / exercise.lateralOffset()));
       }},
      {"over_limit_elevation", "°",
       "where the pass first needs more ring rate than the limit (undefined: never)", 0,
       [pass, this](const AppState&) { return pass(exercise.overLimitElevationDeg()); }},
      {"perfect_loss_elevation", "°",
       "where a perfect gunner at the limit loses the target (undefined: never)", 0,
       [pass, this](const AppState&) { return pass(exercise.perfectGunnerLossElevationDeg()); }},
      {"lost_seconds", "s", "how long your pass has been lost, in total", 0,
       [this](const AppState&) { return exercise.lostSeconds(); }},
      {"first_lost_elevation", "°", "where your pass was first lost (undefined: not yet)", 0,
       [this](const AppState&) { return exercise.firstLostElevationDeg(); }},
  };
}

std::vector<LessonActivity> GunnerLab::lessonActivities() {
  return {
      {"slide", "the enemy on the line of sight slides sideways across it",
       [this](AppState& s) { startSlide(s); }, nullptr},
      {"aim-pass", "a pass across the sky to follow, with its settings and score",
       [this](AppState& s) { exercise.setUp(s.section<GunnerState>()); },
       [this](AppState& s) { return aimControls(*this, s); }},
  };
}

}  // namespace gimbal::labs::gunner
