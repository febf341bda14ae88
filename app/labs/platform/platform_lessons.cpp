// The platform lab's lesson vocabulary: its readouts of the run (when the lamps light, the
// gimbals' rates, how far the four's inner roll leaves its null) and the outer roll's rate
// limit slider. The steps themselves are assets/lessons/08-platforms.toml.
#include <cmath>
#include <optional>

#include "labs/platform/platform_lab.hpp"
#include "labs/platform/platform_panel.hpp"
#include "labs/platform/platform_state.hpp"

namespace gimbal::labs::platform {

namespace {

using namespace gimbal::ui;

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

// |the rate| of four-gimbal i (0 outer roll, 1 pitch, 2 inner roll, 3 azimuth), °/s;
// undefined at the four's own lock, where the rates are none.
double fourRateDeg(const PlatformSample& s, int i) {
  return s.fourRates ? std::abs(rad2deg((*s.fourRates)[i])) : kUndefined;
}

bool limitSlider(PlatformState& s) {
  const double min = kMinServoLimit, max = kMaxServoLimit;
  return ImGui::SliderScalar(ui::placeSlider("limit °/s", 300 * uiUnit()).label.c_str(),
                             ImGuiDataType_Double, &s.servoLimitDegPerS, &min, &max, "%.0f",
                             ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
}

}  // namespace

std::vector<Readout> PlatformLab::readouts() const {
  // A readout of the state's run and its sample at the state's time.
  const auto of = [this](const char* name, const char* unit, const char* meaning, Readouts drawnAs,
                         std::function<ReadoutValue(const PlatformRun&, const PlatformSample&)> f) {
    return Readout{name, unit, meaning, drawnAs, [this, f](const AppState& state) {
                     const PlatformState& s = state.section<PlatformState>();
                     const std::shared_ptr<const PlatformRun> run = runOf(s);
                     return f(*run, run->sample(run->indexAt(s.time)));
                   }};
  };
  using R = const PlatformRun&;
  using X = const PlatformSample&;
  const auto timePast = [](R run, double degrees) {
    const std::optional<std::size_t> i = firstPast(run, degrees);
    return i ? run.time[*i] : kUndefined;
  };
  return {
      {"servo_limit", "°/s", "the four's outer roll rate limit", 0,
       [](const AppState& s) { return s.section<PlatformState>().servoLimitDegPerS; }},
      {"lamp_angle", "°", "the middle angle past which the GIMBAL LOCK lamp lights", 0,
       [](const AppState&) { return kLampDeg; }},
      {"coarse_align_angle", "°", "the middle angle past which the computer gives up: coarse align",
       0, [](const AppState&) { return kCoarseAlignDeg; }},
      {"lamp_factor", "", "1/cos of the lamp's angle: how much faster the inner gimbal turns there",
       0, [](const AppState&) { return 1.0 / std::cos(deg2rad(kLampDeg)); }},
      {"coarse_align_factor", "", "1/cos of the coarse-align angle", 0,
       [](const AppState&) { return 1.0 / std::cos(deg2rad(kCoarseAlignDeg)); }},
      of("lamp_time", "s", "when the middle angle passes the lamp's (undefined: never)", 0,
         [timePast](R run, X) { return timePast(run, kLampDeg); }),
      of("coarse_align_time", "s", "when it passes the coarse-align angle (undefined: never)", 0,
         [timePast](R run, X) { return timePast(run, kCoarseAlignDeg); }),
      of("vehicle_rate", "°/s", "how fast the vehicle turns now, |ω|", 0,
         [](R, X x) { return rad2deg(x.omega.norm()); }),
      of("largest_three_rate", "°/s", "the three gimbals' largest rate over the run", 0,
         [](R run, X) { return run.largestThreeRateDeg.back(); }),
      of("largest_four_rate", "°/s", "the four gimbals' largest rate over the run", 0,
         [](R run, X) { return run.largestFourRateDeg.back(); }),
      of("inner_roll_max", "°", "how far the four's inner roll leaves its null over the run",
         kInnerRoll, [](R run, X) { return largestInnerRoll(run); }),
      of("outer_roll_rate", "°/s", "|rate| of the four's outer roll now", 0,
         [](R, X x) { return fourRateDeg(x, 0); }),
      of("inner_roll_rate", "°/s", "|rate| of the four's inner roll now", kInnerRoll,
         [](R, X x) { return fourRateDeg(x, 2); }),
      of("azimuth_rate", "°/s", "|rate| of the four's azimuth gimbal now", 0,
         [](R, X x) { return fourRateDeg(x, 3); }),
  };
}

std::vector<LessonActivity> PlatformLab::lessonActivities() {
  return {{"limit-slider", "a slider for the outer roll's rate limit", nullptr,
           [](AppState& s) { return limitSlider(s.section<PlatformState>()); }}};
}

}  // namespace gimbal::labs::platform
