#include "labs/interpolate/interpolate_panel.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "labs/interpolate/interpolate_scene.hpp"
#include "labs/interpolate/interpolate_state.hpp"
#include "ui/plot.hpp"
#include "ui/sequence_picker.hpp"

namespace gimbal::labs::interpolate {

using namespace gimbal::ui;

namespace {

const ImVec2 kPlotSize{0, 100};  // the sidebar's width

PlotOptions timePlot(const char* title, const InterpolateModel& m) {
  PlotOptions o;
  o.title = title;
  o.size = kPlotSize;
  o.cursorX = m.state.time;
  o.yMin = 0.0;
  o.yLabelWidth = 56;  // the same in both plots, so that their times line up
  return o;
}

std::vector<PlotSeries> shownSeries(const InterpolateModel& m,
                                    const std::vector<double> PathSeries::*values) {
  std::vector<PlotSeries> series;
  for (Interpolation method : kInterpolations) {
    if (!shows(m.state.show, method)) continue;
    series.push_back({methodName(method), panelColor(method), &(m.run->path(method).*values)});
  }
  return series;
}

// The table's header after the paths' names, and where it starts.
constexpr const char* kPathHeader = " length     |ω| now   max/mean  to go";
constexpr float kPathColumn = 90.0f;

// One path of the table: the path's length, |ω| now, the largest over the mean, still to go;
// in columns, or `stacked` as named terms that wrap where the columns would not fit.
void pathRow(const InterpolateModel& m, Interpolation method, bool stacked) {
  const PathSeries& p = m.run->path(method);
  const std::optional<double> now = angularSpeed(method, m.run->ends(), m.s);
  // Where nlerp is undefined (through the zero quaternion) its numbers are "undef", and the
  // line below the table says why.
  char length[32] = "  undef ", speed[32] = "  undef   ", ratio[32] = "  undef", toGo[32];
  if (p.lengthDeg) std::snprintf(length, sizeof length, "%7.1f°", *p.lengthDeg);
  if (now) std::snprintf(speed, sizeof speed, "%7.1f°/s", rad2deg(*now) / m.state.duration);
  if (p.lengthDeg) {
    std::snprintf(ratio, sizeof ratio, "%6.3f",
                  p.meanSpeedDeg > 0.0 ? p.maxSpeedDeg / p.meanSpeedDeg : 1.0);
  }
  std::snprintf(
      toGo, sizeof toGo, "%6.1f°",
      rad2deg(angleBetween(m.at(method), fromEuler(m.run->ends().sequence, m.run->ends().to))));
  if (stacked) {
    const ImVec4 white = ImGui::GetStyleColorVec4(ImGuiCol_Text);
    const auto named = [](const char* name, const char* value) {
      std::string v = value;
      v.erase(0, v.find_first_not_of(' '));
      return std::string(name) + " " + v;
    };
    ui::terms({{methodName(method), panelColor(method)},
               {named("length", length), white},
               {named("|ω| now", speed), white},
               {named("max/mean", ratio), white},
               {named("to go", toGo), white}});
    return;
  }
  wrapped(panelColor(method), "%-6s", methodName(method));
  ImGui::SameLine(kPathColumn * uiUnit());
  wrapped("%s  %s  %s  %s", length, speed, ratio, toGo);
}

void shortWayLine(const InterpolateModel& m, Readouts hidden) {
  const InterpolationRun& run = *m.run;
  if (run.quaternions().flipped) {
    wrapped(kGood, "q_A·q_B = %.3f < 0: q_B flipped to −q_B", run.endsDot());
  } else if (run.endsDot() < 0.0 && (hidden & kTurns)) {
    wrapped(kBad, "q_A·q_B = %.3f, not flipped", run.endsDot());
  } else if (run.endsDot() < 0.0) {
    wrapped(kBad, "q_A·q_B = %.3f, not flipped: slerp turns %.1f°", run.endsDot(),
            rad2deg(run.slerpTurn().angle));
  } else {
    wrapped(kDim, "q_A·q_B = %.3f ≥ 0: no flip needed", run.endsDot());
  }
}

}  // namespace

ImVec4 panelColor(Interpolation method) {
  const Eigen::Vector3f c = methodColor(method);
  return {c.x(), c.y(), c.z(), 1.0f};
}

void drawReadout(const InterpolateModel& m, const PanelStyle&, Readouts hidden) {
  wrapped("t = %.2f s of %.1f s   s = %.3f   %s", m.state.time, m.state.duration, m.s,
          m.state.sequence.name().c_str());
  wrapped("A = (%g, %g, %g)°   B = (%g, %g, %g)°", m.state.fromDeg[0], m.state.fromDeg[1],
          m.state.fromDeg[2], m.state.toDeg[0], m.state.toDeg[1], m.state.toDeg[2]);
  // Hidden with the turns: from the shortest turn the long way's 360° − it is a subtraction.
  if (!(hidden & kTurns)) wrapped("the shortest turn from A to B: %.1f°", m.run->shortestDeg());
  shortWayLine(m, hidden);
  if (hidden & kTurns) {
    hiddenUntilRevealed("how far each path turns");
  } else {
    const bool stacked =
        ui::roomLeft() < kPathColumn * uiUnit() + ImGui::CalcTextSize(kPathHeader).x;
    if (!stacked) {
      wrapped(kDim, "path");
      ImGui::SameLine(kPathColumn * uiUnit());
      wrapped(kDim, "%s", kPathHeader);
    }
    for (Interpolation method : kInterpolations) pathRow(m, method, stacked);
    if (shows(m.state.show, Interpolation::Nlerp) && !m.run->path(Interpolation::Nlerp).lengthDeg) {
      wrapped(kBad, "nlerp is undefined at s = 0.5: its straight line passes");
      wrapped(kBad, "through the zero quaternion (q_B = −q_A)");
    }
  }
  ImGui::Separator();
  if (hidden & kTurns) {
    // Slerp's |ω| is its whole turn over the duration: the plot's scale would answer.
    hiddenUntilRevealed("the plots");
    return;
  }
  plot(timePlot("|ω|, °/s", m), m.run->time(), shownSeries(m, &PathSeries::speedDeg));
  plot(timePlot("still to go, °", m), m.run->time(), shownSeries(m, &PathSeries::toGoDeg));
}

void drawControls(InterpolateState& s, Widgets& widgets) {
  wrapped("sequence");
  ui::sameLineIfFits(100 * uiUnit());  // the picker's combo
  // Switching intrinsic ↔ extrinsic keeps both attitudes: B's angles reverse with A's.
  const bool intrinsic = s.sequence.intrinsic;
  ui::sequencePicker(s.sequence, s.fromDeg[0], s.fromDeg[2], widgets);
  if (s.sequence.intrinsic != intrinsic) std::swap(s.toDeg[0], s.toDeg[2]);
  widgets.triple("A", "from", s.fromDeg.data(), -180.0, 180.0, "%.1f°");
  widgets.triple("B", "to", s.toDeg.data(), -180.0, 180.0, "%.1f°");
  widgets.checkbox("short way: flip q_B to q_A's side", s.shortWay);
  wrapped("show");
  const struct {
    InterpolationShow show;
    const char* label;
  } choices[] = {{InterpolationShow::All, "all"},
                 {InterpolationShow::Euler, "Euler"},
                 {InterpolationShow::Slerp, "slerp"},
                 {InterpolationShow::Nlerp, "nlerp"}};
  for (const auto& c : choices) {
    ui::sameLineIfFits(ui::radioButtonWidth(c.label));
    if (ImGui::RadioButton(c.label, s.show == c.show) && s.show != c.show) {
      s.show = c.show;
      widgets.changed = true;
    }
  }
  widgets.number("A to B in", "duration", s.duration, kMinDuration, kMaxDuration, "%.1f s");
  s.time = std::min(s.time, s.duration);
  widgets.number("t", "time", s.time, 0.0, s.duration, "%.2f s");
}

}  // namespace gimbal::labs::interpolate
