// The interpolation lab's lesson steps: why the Euler path near lock is so long, which path
// turns at a constant rate, and slerp without the flip. Each answers from the live paths.
#include "labs/interpolate/interpolate_lab.hpp"
#include "labs/interpolate/interpolate_panel.hpp"
#include "labs/interpolate/interpolate_state.hpp"
#include "labs/state_file.hpp"

namespace gimbal::labs::interpolate {

namespace {

using namespace gimbal::ui;

// A preset's state, shown half way with the lab's own camera.
InterpolateState& presetAt(AppState& s, const char* preset) {
  setUpFromPreset(s, preset);
  return s.section<InterpolateState>();
}

void lengthLine(const InterpolationRun& run, Interpolation method) {
  const PathSeries& p = run.path(method);
  if (!p.lengthDeg) {
    wrapped(panelColor(method), "%s: undefined, its straight line passes through 0.",
            methodName(method));
    return;
  }
  wrapped(panelColor(method), "%s: the body turns %.1f° in all; |ω| at most %.3g of its mean.",
          methodName(method), *p.lengthDeg, p.maxSpeedDeg / p.meanSpeedDeg);
}

void nearLockAnswer(const InterpolateModel& m) {
  const InterpolationRun& run = *m.run;
  wrapped(kAnswer, "A and B are only %.1f° apart: that is slerp's whole turn.", run.shortestDeg());
  for (Interpolation method : kInterpolations) lengthLine(run, method);
  wrapped(kAnswer,
          "Near β = 90° the first and third axes nearly line up, so two attitudes this close "
          "can have α and γ 170° apart: only α − γ moves the body much, and B's α − γ is 340° "
          "from A's. Mixing the angles runs α − γ through all 340°: the orange trails swing far "
          "off the short arc. Slerp and nlerp never look at the angles.");
}

void rateAnswer(const InterpolateModel& m) {
  const InterpolationRun& run = *m.run;
  for (Interpolation method : kInterpolations) lengthLine(run, method);
  wrapped(kAnswer,
          "Only slerp turns at a constant rate, about one fixed axis. nlerp runs along the same "
          "arc (its trails lie on slerp's and its length is the same) but its straight chord "
          "through the quaternion sphere is traversed evenly, so the body turns at 2 sin Ω/|p|²: "
          "fastest half way. The Euler path is neither the shortest nor even.");
}

void longWayAnswer(const InterpolateModel& m) {
  const InterpolationRun& run = *m.run;
  wrapped(kAnswer,
          "q_A·q_B = %.3f: q_B is on the far side of the quaternion sphere. Unflipped, slerp "
          "turns %.1f°, the long way round; −q_B is the same attitude B, and from it the turn is "
          "%.1f°.",
          run.endsDot(), rad2deg(run.slerpTurn().angle), run.shortestDeg());
  wrapped(kAnswer,
          "The still-to-go plot shows the detour: slerp's angle to B rises to 180° before it "
          "falls. Press W to flip q_B. (The Euler angles go from 170° to −170° through 0°: "
          "they take the long way too, %.1f°, and no flip can help them.)",
          *run.path(Interpolation::EulerLinear).lengthDeg);
}

}  // namespace

std::vector<LessonStep> InterpolateLab::lessonSteps() {
  return {
      {"Interpolation", "Three ways near lock",
       "A and B are close, and both near β = 90°. Play the three ways from A to B (Space). Why "
       "is the Euler path so much longer than slerp's?",
       [](AppState& s) { presetAt(s, "interpolate-near-lock").time = 0.0; }, nullptr,
       [](const AppState&, const LabView& v) { nearLockAnswer(InterpolateView::of(v)); }},
      {"Interpolation", "A constant rate",
       "Far from lock, which of the three turns the body at a constant rate? Look at |ω|.",
       [](AppState& s) { presetAt(s, "interpolate-regular").time = 2.0; }, nullptr,
       [](const AppState&, const LabView& v) { rateAnswer(InterpolateView::of(v)); }},
      {"Interpolation", "The long way round",
       "From α = 170° to α = −170° about z, slerp without the flip of q_B. How far does it turn?",
       [](AppState& s) {
         InterpolateState& i = presetAt(s, "interpolate-regular");
         i.fromDeg = {170.0, 0.0, 0.0};
         i.toDeg = {-170.0, 0.0, 0.0};
         i.shortWay = false;
         i.show = InterpolationShow::Slerp;
         i.time = 2.0;
       },
       nullptr, [](const AppState&, const LabView& v) { longWayAnswer(InterpolateView::of(v)); },
       kTurns},
  };
}

}  // namespace gimbal::labs::interpolate
