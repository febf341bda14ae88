#include "labs/platform/platform_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "labs/platform/platform_scene.hpp"
#include "labs/platform/platform_state.hpp"
#include "ui/plot.hpp"

namespace gimbal::labs::platform {

using namespace gimbal::ui;

namespace {

const ImVec2 kPlotSize{0, 62};  // the sidebar's width

ImVec4 colorOf(GimbalRole role) {
  const Eigen::Vector3f c = roleColor(role);
  return {c.x(), c.y(), c.z(), 1.0f};
}

// The three gimbals' series are inner, middle, outer; the four's outer roll .. azimuth.
constexpr GimbalRole kThreeRoles[3] = {GimbalRole::Azimuth, GimbalRole::Pitch,
                                       GimbalRole::OuterRoll};
constexpr GimbalRole kFourRoles[4] = {GimbalRole::OuterRoll, GimbalRole::Pitch,
                                      GimbalRole::InnerRoll, GimbalRole::Azimuth};
const char* const kThreeNames[3] = {"inner (az)", "middle", "outer"};
const char* const kFourNames[4] = {"outer roll", "pitch", "inner roll", "azimuth"};
// The plots' legends, short enough to fit beside their titles.
const char* const kThreeShort[3] = {"inner", "middle", "outer"};
const char* const kFourShort[4] = {"o. roll", "pitch", "i. roll", "az"};

PlotOptions timePlot(const char* title, const PlatformModel& m) {
  PlotOptions o;
  o.title = title;
  o.size = kPlotSize;
  o.cursorX = m.now().t;
  o.yLabelWidth = 56;  // the same in every plot, so that their times line up
  return o;
}

template <std::size_t N>
std::vector<PlotSeries> seriesOf(const std::array<std::vector<double>, N>& values,
                                 const GimbalRole (&roles)[N], const char* const (&names)[N]) {
  std::vector<PlotSeries> series;
  for (std::size_t i = 0; i < N; ++i) series.push_back({names[i], colorOf(roles[i]), &values[i]});
  return series;
}

void lamp(const char* name, bool lit, const ImVec4& color) {
  const std::string text = lit ? "[" + std::string(name) + "]" : " " + std::string(name) + " ";
  ui::sameLineIfFits(ImGui::CalcTextSize(text.c_str()).x);
  wrapped(lit ? color : kDim, "%s", text.c_str());
}

// Where the four gimbals' half of the table starts, at size unit 1: clear of the three's
// widest rate, "none".
constexpr float kFourColumn = 218.0f;
// A table's own width: its name, angle and rate columns.
constexpr float kCellWidth = 215.0f;

// One cell of the gimbal table at (x, y) in the window: a name, an angle and its signed rate
// ("none" where none exists: the outer and inner of the three at lock). Where the panel is
// narrower than a table (a large font scale), the three as a row that wraps, not columns.
void cell(float x, float y, const char* name, double degrees, std::optional<double> rate,
          const ImVec4& color) {
  const float u = uiUnit();
  char angle[24], speed[24] = " none";
  std::snprintf(angle, sizeof angle, "%7.1f°", degrees);
  if (rate) std::snprintf(speed, sizeof speed, "%+5.0f", printable(*rate, 0));
  const ImVec4 speedColor = rate ? ImGui::GetStyleColorVec4(ImGuiCol_Text) : kPinned;
  ImGui::SetCursorPos(ImVec2(x * u, y));
  if (ui::roomLeft() < kCellWidth * u) {
    ui::terms(
        {{name, color}, {angle, ImGui::GetStyleColorVec4(ImGuiCol_Text)}, {speed, speedColor}});
    return;
  }
  ImGui::TextColored(color, "%s", name);
  ImGui::SetCursorPos(ImVec2((x + 92) * u, y));
  ImGui::TextUnformatted(angle);
  ImGui::SetCursorPos(ImVec2((x + 160) * u, y));
  ImGui::TextColored(speedColor, "%s", speed);
}

void drawNow(const PlatformModel& m, Readouts hidden) {
  const PlatformRun& run = *m.run;
  const PlatformSample& s = m.now();
  const std::size_t i = m.index;
  wrapped("t = %.2f s of %.0f s   path: %s", s.t, m.state.duration, pathName(m.state.path));
  // The middle gimbal's own angle, as the table gives it; the lamps watch its size.
  wrapped("middle %+.2f°", printable(run.threeDeg[1][i], 2));
  lamp("GIMBAL LOCK", run.middleDeg[i] > kLampDeg, kWarn);
  lamp("COARSE ALIGN", run.middleDeg[i] > kCoarseAlignDeg, kBad);
  lamp("LOCK", s.threeLocked, kPinned);
  // The two tables side by side where they fit, else the four gimbals' below the three's.
  const float u = uiUnit();
  const bool beside = ui::roomLeft() >= (kFourColumn + kCellWidth) * u;
  const auto header = [](const char* gimbals) { wrapped(kDim, "%s   angle  °/s", gimbals); };
  header("3 gimbals");
  if (beside) {
    ImGui::SameLine(ImGui::GetCursorPosX() + kFourColumn * u);
    header("4 gimbals");
  }
  const float left = ImGui::GetCursorPosX() / u;
  const auto threeRow = [&](std::size_t k, float y) {
    std::optional<double> rate;  // at lock only the middle gimbal's exists
    if (s.threeRates) {
      rate = rad2deg((*s.threeRates)[static_cast<int>(k)]);
    } else if (k == 1) {
      rate = rad2deg(s.threeMiddleRate);
    }
    cell(left, y, kThreeNames[k], run.threeDeg[k][i], rate, colorOf(kThreeRoles[k]));
  };
  const float fourLeft = beside ? left + kFourColumn : left;
  const auto fourRow = [&](std::size_t k, float y) {
    if (k == 2 && (hidden & kInnerRoll)) {
      ImGui::SetCursorPos(ImVec2(fourLeft * u, y));
      wrapped(kDim, "inner roll: reveal to see");
      return;
    }
    cell(fourLeft, y, kFourNames[k], run.fourDeg[k][i],
         s.fourRates ? std::optional(rad2deg((*s.fourRates)[static_cast<int>(k)])) : std::nullopt,
         colorOf(kFourRoles[k]));
  };
  if (beside) {
    for (std::size_t k = 0; k < 4; ++k) {
      const float y = ImGui::GetCursorPosY();
      if (k < 3) threeRow(k, y);
      fourRow(k, y);
    }
  } else {
    for (std::size_t k = 0; k < 3; ++k) threeRow(k, ImGui::GetCursorPosY());
    header("4 gimbals");
    for (std::size_t k = 0; k < 4; ++k) fourRow(k, ImGui::GetCursorPosY());
  }
  wrapped("largest rate so far: 3 gimbals %.0f°/s, 4 gimbals %.0f°/s", run.largestThreeRateDeg[i],
          run.largestFourRateDeg[i]);
  wrapped("past 70°: %.2f s   past 85°: %.2f s", run.past70[i], run.past85[i]);
  if (s.threeLocked) {
    const Eigen::Vector3d lost = lostAxis(s.three);
    const Eigen::Vector3d body = s.q.toActive().transpose() * lost;
    wrapped(kPinned, "LOCK: cannot follow a turn about (%.2f, %.2f, %.2f),", printable(lost[0], 2),
            printable(lost[1], 2), printable(lost[2], 2));
    wrapped(kPinned, "  the vehicle's (%.2f, %.2f, %.2f)", printable(body[0], 2),
            printable(body[1], 2), printable(body[2], 2));
  }
}

void drawPlots(const PlatformModel& m, Readouts hidden) {
  const PlatformRun& run = *m.run;
  PlotOptions middle = timePlot("|middle| °, lines at 70, 85, 90", m);
  middle.size.y = 80;
  middle.yMin = 0.0;
  middle.yMax = 95.0;
  middle.lines = {{kLampDeg, kWarn, ""}, {kCoarseAlignDeg, kBad, ""}, {90.0, kPinned, ""}};
  plot(middle, run.time, {{"3 gimbals", colorOf(GimbalRole::Pitch), &run.middleDeg}});
  plot(timePlot("3: °", m), run.time, seriesOf(run.threeDeg, kThreeRoles, kThreeShort));
  PlotOptions threeRates = timePlot("3: °/s", m);
  threeRates.logY = true;
  threeRates.yMin = 1e-2;
  threeRates.yMax = 1e4;
  plot(threeRates, run.time, seriesOf(run.threeRateDeg, kThreeRoles, kThreeShort));
  if (hidden & kInnerRoll) {
    hiddenUntilRevealed("the four's plots");
    return;
  }
  plot(timePlot("4: °", m), run.time, seriesOf(run.fourDeg, kFourRoles, kFourShort));
  PlotOptions fourRates = threeRates;
  fourRates.title = "4: °/s";
  plot(fourRates, run.time, seriesOf(run.fourRateDeg, kFourRoles, kFourShort));
}

}  // namespace

void drawReadout(const PlatformModel& m, const PanelStyle&, Readouts hidden) {
  drawNow(m, hidden);
  ImGui::Separator();
  drawPlots(m, hidden);
}

void drawControls(PlatformState& s, Widgets& widgets) {
  if (ImGui::BeginCombo(ui::placeSlider("path", 160 * uiUnit()).label.c_str(), pathName(s.path))) {
    for (PlatformPath path : {PlatformPath::PitchOver, PlatformPath::BarrelRoll,
                              PlatformPath::Tumble, PlatformPath::Rates}) {
      if (ImGui::Selectable(pathName(path), s.path == path) && s.path != path) {
        s.path = path;
        widgets.changed = true;
      }
    }
    ImGui::EndCombo();
  }
  if (s.path == PlatformPath::Rates) {
    widgets.triple("p q r °/s", "rates", s.ratesDegPerS.data(), -kMaxRateDegPerS, kMaxRateDegPerS,
                   "%.1f");
  }
  widgets.number("outer roll limit", "servo-limit", s.servoLimitDegPerS, kMinServoLimit,
                 kMaxServoLimit, "%.0f °/s",
                 ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
  wrapped("show");
  ui::sameLineIfFits(ui::radioButtonWidth("3 gimbals"));
  if (ImGui::RadioButton("3 gimbals", s.view == PlatformView::Three) &&
      s.view != PlatformView::Three) {
    s.view = PlatformView::Three;
    widgets.changed = true;
  }
  ui::sameLineIfFits(ui::radioButtonWidth("4 gimbals"));
  if (ImGui::RadioButton("4 gimbals", s.view == PlatformView::Four) &&
      s.view != PlatformView::Four) {
    s.view = PlatformView::Four;
    widgets.changed = true;
  }
  widgets.number("run", "duration", s.duration, kMinDuration, kMaxDuration, "%.0f s");
  s.time = std::min(s.time, s.duration);
  widgets.number("t", "time", s.time, 0.0, s.duration, "%.2f s");
}

}  // namespace gimbal::labs::platform
