// The platform lab's lesson steps: where the lamp lights and why at 70°, why four gimbals never
// lock, and an outer roll too slow to hold the inner roll. Each answers from the live run.
#include <cmath>
#include <optional>

#include "labs/platform/platform_lab.hpp"
#include "labs/platform/platform_panel.hpp"
#include "labs/platform/platform_state.hpp"
#include "labs/state_file.hpp"

namespace gimbal::labs::platform {

namespace {

using namespace gimbal::ui;

PlatformState& presetAt(AppState& s, const char* preset) {
  setUpFromPreset(s, preset);
  return s.section<PlatformState>();
}

// The first time the middle angle is past `degrees`.
std::optional<std::size_t> firstPast(const PlatformRun& run, double degrees) {
  for (std::size_t i = 0; i < run.size(); ++i) {
    if (run.middleDeg[i] > degrees) return i;
  }
  return std::nullopt;
}

double largestInnerRoll(const PlatformRun& run) {
  double largest = 0.0;
  for (double v : run.fourDeg[2]) largest = std::max(largest, std::abs(v));
  return largest;
}

void lampAnswer(const PlatformModel& m) {
  const PlatformRun& run = *m.run;
  for (double degrees : {kLampDeg, kCoarseAlignDeg}) {
    if (const std::optional<std::size_t> i = firstPast(run, degrees)) {
      wrapped(kAnswer,
              "The middle angle passes %.0f° at t = %.2f s: the inner gimbal then turns 1/cos "
              "%.0f° = %.1f times as fast as the vehicle turns about the axis square to the "
              "outer and middle axes, and the outer nearly as fast.",
              degrees, run.time[*i], degrees, 1 / std::cos(deg2rad(degrees)));
    }
  }
  wrapped(kAnswer,
          "The factor grows as 1/cos of the middle angle: ×2.9 at 70°, ×11.5 at 85°, ×57 at "
          "89°, and at 90° no rate is enough. This run's three gimbals reach %.0f°/s; the "
          "vehicle itself turns at %.1f°/s now.",
          run.largestThreeRateDeg.back(), rad2deg(m.now().omega.norm()));
  wrapped(kAnswer,
          "Apollo's computer looked at the middle angle every 480 ms. A warning at 89° would "
          "come with the gimbals already racing; 70° leaves the crew room to steer away, and "
          "past 85° the computer gave the alignment up (coarse align) rather than let the "
          "gimbals run away.");
}

void fourAnswer(const PlatformModel& m) {
  const PlatformRun& run = *m.run;
  wrapped(kAnswer,
          "The inner roll stays within %.1f° of its null over the whole run, and the four "
          "gimbals never need more than %.0f°/s (the three: %.0f°/s).",
          largestInnerRoll(run), run.largestFourRateDeg.back(), run.largestThreeRateDeg.back());
  wrapped(kAnswer,
          "Inside the outer roll, the pitch, inner roll and azimuth axes are square to each "
          "other while the inner roll is at its null (their determinant is cos of the inner "
          "roll): together they can take any turn. The outer roll is the spare: servoed from "
          "the inner roll's error, it turns so that the inner roll returns to null. The four can "
          "lock too, with the inner roll at ±90°: the servo keeps it far from there.");
}

// |the rate| of four-gimbal i (0 outer roll, 1 pitch, 2 inner roll, 3 azimuth), °/s; 0 at
// the four's own lock, where the rates are none.
double fourRateDeg(const PlatformSample& s, int i) {
  return s.fourRates ? std::abs(rad2deg((*s.fourRates)[i])) : 0.0;
}

void servoAnswer(const PlatformLab& lab, const PlatformState& s) {
  const std::shared_ptr<const PlatformRun> run = lab.runOf(s);
  const PlatformSample& now = run->sample(run->indexAt(s.time));
  PlatformState fast = s;
  fast.servoLimitDegPerS = 360.0;
  wrapped(kAnswer,
          "With the outer roll limited to %.0f°/s the inner roll leaves its null by up to %.1f°; "
          "at 360°/s by %.1f°.",
          s.servoLimitDegPerS, largestInnerRoll(*lab.runOf(s)), largestInnerRoll(*lab.runOf(fast)));
  wrapped(kAnswer,
          "The barrel roll turns the vehicle about its nose, the outer roll's own axis, at "
          "30°/s. An outer roll slower than that leaves the rest to the gimbals inside it: "
          "now the outer roll turns at %.0f°/s, the inner roll at %.0f°/s and the azimuth at "
          "%.0f°/s. The inner roll drifts off its null; the margin it eats is what stands "
          "between the four gimbals and their own lock at ±90°.",
          fourRateDeg(now, 0), fourRateDeg(now, 2), fourRateDeg(now, 3));
}

bool limitSlider(PlatformState& s) {
  ImGui::SetNextItemWidth(300 * uiUnit());
  const double min = kMinServoLimit, max = kMaxServoLimit;
  return ImGui::SliderScalar("limit °/s", ImGuiDataType_Double, &s.servoLimitDegPerS, &min, &max,
                             "%.0f", ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
}

}  // namespace

std::vector<LessonStep> PlatformLab::lessonSteps() {
  return {
      {"Inertial platforms", "The GIMBAL LOCK lamp",
       "The vehicle pitches up through the vertical with a slight yaw. Play it (Space). Where "
       "does the lamp light, and why at 70° and not 89°?",
       [](AppState& s) { presetAt(s, "platform-pitch-over").time = 5.0; }, nullptr,
       [](const AppState&, const LabView& v) { lampAnswer(PlatformLabView::of(v)); }},
      {"Inertial platforms", "Four gimbals",
       "The same pitch-over on the four-gimbal platform. Why do the four gimbals stay clear of "
       "lock here?",
       [](AppState& s) {
         PlatformState& p = presetAt(s, "platform-pitch-over");
         p.view = PlatformView::Four;
         p.time = 9.0;
       },
       nullptr, [](const AppState&, const LabView& v) { fourAnswer(PlatformLabView::of(v)); }},
      {"Inertial platforms", "A slow outer roll",
       "A barrel roll with the nose 80° up. Lower the outer roll's rate limit with the slider. "
       "What happens to the inner roll?",
       [](AppState& s) {
         PlatformState& p = presetAt(s, "platform-pitch-over");
         p.path = PlatformPath::BarrelRoll;
         p.duration = 24.0;
         p.servoLimitDegPerS = 5.0;
         p.view = PlatformView::Four;
         p.time = 12.0;
       },
       [](AppState& s) { return limitSlider(s.section<PlatformState>()); },
       [this](const AppState& s, const LabView&) {
         servoAnswer(*this, s.section<PlatformState>());
       },
       kInnerRoll},
  };
}

}  // namespace gimbal::labs::platform
