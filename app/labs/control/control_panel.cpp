#include "labs/control/control_panel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/attitude.hpp"
#include "labs/control/control_state.hpp"
#include "ui/plot.hpp"

namespace gimbal::labs::control {

using namespace gimbal::ui;

namespace {

const ImVec4 kWhite{1.0f, 1.0f, 1.0f, 1.0f};
const ImVec4 kOrange{1.00f, 0.60f, 0.20f, 1.0f};  // the other law, as its ghost
const ImVec4 kViolet{0.80f, 0.60f, 1.00f, 1.0f};  // the turn still to go, as the eigenaxis
// As wide as the sidebar, this tall (at uiUnit() 1).
const ImVec2 kPlotSize{0, 84};

void vectorText(const char* name, const Eigen::Vector3d& v, const char* unit = "") {
  wrapped("%s = (% .4f, % .4f, % .4f)%s", name, printable(v[0]), printable(v[1]), printable(v[2]),
          unit);
}

void quaternionText(const char* name, const EulerParams& q) {
  const Eigen::Vector4d e = q.toVector();
  wrapped("%s = (% .4f, % .4f, % .4f, % .4f)", name, printable(e[0]), printable(e[1]),
          printable(e[2]), printable(e[3]));
}

PlotOptions plotOptions(const char* title, const ControlModel& m) {
  PlotOptions o;
  o.title = title;
  o.size = kPlotSize;
  o.cursorX = m.now().t;
  o.yLabelWidth = 80;  // "-0.00178": the same in every plot, so that their times line up
  return o;
}

// The series up to sample `last`, a gap after it (the plot skips values that are not finite):
// while the whole run is concealed, what comes later would answer the question.
std::vector<double> upTo(const std::vector<double>& values, std::size_t last) {
  std::vector<double> shown = values;
  for (std::size_t i = last + 1; i < shown.size(); ++i) {
    shown[i] = std::numeric_limits<double>::quiet_NaN();
  }
  return shown;
}

void drawPlots(const ControlModel& m, Readouts hidden) {
  const ControlRun& run = *m.run;
  const std::vector<double>& x = run.time;
  const std::size_t last = hidden & kWholeTurn ? m.index : x.size();
  const std::vector<double> V = upTo(run.V, last), kinetic = upTo(run.kinetic, last),
                            potential = upTo(run.potential, last),
                            VdotDifference = upTo(run.VdotDifference, last),
                            Vdot = upTo(run.Vdot, last), eta = upTo(run.eta, last);

  PlotOptions v = plotOptions("", m);
  v.yMin = 0.0;
  plot(v, x, {{"V", kWhite, &V}, {"½ωᵀIω", kCarrier, &kinetic}, {"potential", kWarn, &potential}});

  // V̇ ≤ 0: the top of the plot is 0, in green.
  PlotOptions vdot = plotOptions("dV/dt", m);
  vdot.yMax = 0.0;
  vdot.lines = {{0.0, kGood, ""}};
  plot(vdot, x,
       {{"ΔV/Δt", kWhite, &VdotDifference},
        {"−ωᵀK_dω", ImVec4(kWarn.x, kWarn.y, kWarn.z, 0.6f), &Vdot}});

  PlotOptions etaPlot = plotOptions("", m);
  etaPlot.yMin = -1.1;
  etaPlot.yMax = 1.1;
  etaPlot.lines = {{1.0, kGood, "+1"}, {-1.0, kGood, "−1"}};
  plot(etaPlot, x, {{"η_e", kWhite, &eta}});

  if (hidden & kWholeTurn) {
    hiddenUntilRevealed("the angles over the whole run");
    return;
  }
  PlotOptions angles = plotOptions("angle, °", m);
  angles.yMin = 0.0;
  std::vector<PlotSeries> series = {{"turned", kWhite, &run.turnedDeg},
                                    {"to go", kViolet, &run.toGoDeg}};
  if (m.other) {
    series.push_back({lawName(m.other->law), kOrange, &m.other->turnedDeg});
  }
  plot(angles, x, series);
}

// An axis that must stay nonzero: an edit to the zero vector is undone.
void axisSliders(const char* label, const char* name, Eigen::Vector3d& axis, Widgets& widgets) {
  Eigen::Vector3d edited = axis;
  widgets.triple(label, name, edited.data(), -1.0, 1.0, "%.2f");
  if (edited.norm() > 0.0) axis = edited;
}

// dV/dt written out term by term with the live numbers (core lyapunovTerms), and LaSalle's
// conclusion (docs/math.md §5, stability).
void lyapunovDerivation(const ControlModel& m) {
  ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
  if (!ui::collapsingHeader("why V falls: dV/dt term by term")) return;
  const ControlRun& run = *m.run;
  const AttitudeState& state = m.now().state;
  const LyapunovTerms t = lyapunovTerms(bodyOf(m.state), run.controller, state);
  // d/dt rather than a dot: ImGui draws a combining dot at one height, over ω like an accent.
  // Wrapped between terms, so that no row is wider than the sidebar at any font scale.
  wrapped(kWhite,
          "dV/dt = ωᵀI dω/dt + 2k[ε_eᵀ dε_e/dt + (η_e − s) dη_e/dt], s = %+.0f, the η_e the law "
          "steers to",
          t.target);
  wrapped(kWhite, "ωᵀI dω/dt = ωᵀu − ωᵀ(ω×Iω) = %.3g − %.1g", t.powerOfU, std::abs(t.gyroscopic));
  wrapped(kWhite, "ωᵀu = −ωᵀK_dω − k·s·ωᵀε_e = %.3g + %.3g", t.damping + 0.0,
          t.stiffnessWork + 0.0);
  wrapped(kWhite, "2k[ε_eᵀ dε_e/dt + (η_e − s) dη_e/dt] = k·s·ωᵀε_e = %.3g", t.potentialRate + 0.0);
  wrapped(kWhite, "sum: the k·s·ωᵀε_e cancel, dV/dt = −ωᵀK_dω = %.3g", t.total() + 0.0);
  wrapped(kDim,
          "dV/dt = 0 only where ω = 0. LaSalle: the motion tends to the largest invariant set "
          "in {dV/dt = 0}; staying there keeps ω = 0 for all time, so dω/dt = 0 and u = 0, hence "
          "k·ε_e = 0: "
          "ε_e = 0, η_e = ±1, the desired attitude (both signs are the same attitude).");
}

}  // namespace

void drawReadout(const ControlModel& m, const PanelStyle&, Readouts hidden) {
  const ControlRun& run = *m.run;
  const SimulationSample& now = m.now();
  wrapped("t = %.2f s   %s", now.t, lawFormula(run.law));
  quaternionText("q  ", now.state.q);
  quaternionText("q_e", now.qe);
  vectorText("ω", now.state.omega, " rad/s");
  vectorText("u", now.torque);
  const std::size_t i = m.index;
  // Three significant digits: V and dV/dt span decades within a run.
  wrapped("V = %.3g = ½ωᵀIω %.3g + %.3g", now.V, run.kinetic[i], run.potential[i]);
  // + 0.0: at rest −ωᵀK_dω is −0, printed as 0.
  wrapped("dV/dt = −ωᵀK_dω = %.3g   (ΔV/Δt %.3g)", now.Vdot + 0.0, run.VdotDifference[i]);
  wrapped(kDim, "ΔV/Δt and −ωᵀK_dω differ by %.1e at most", run.largestVdotGap);
  lyapunovDerivation(m);
  if (hidden & kWholeTurn) {
    // Which way round is the question: the angle still to go answers it.
    wrapped("turned %.1f°", run.turnedDeg[i]);
  } else {
    char turned[48], toGo[24];
    std::snprintf(turned, sizeof turned, "turned %.1f°, still to go", run.turnedDeg[i]);
    std::snprintf(toGo, sizeof toGo, "%.1f°", run.toGoDeg[i]);
    ui::terms({{turned, ImGui::GetStyleColorVec4(ImGuiCol_Text)}, {toGo, kViolet}});
  }
  if (hidden & kWholeTurn) {
    hiddenUntilRevealed("how far the run turns by its end");
  } else {
    char turned[48], other[48] = "";
    std::snprintf(turned, sizeof turned, "turned by the end of the run: %.1f°",
                  run.turnedDeg.back());
    if (m.other) {
      std::snprintf(other, sizeof other, "%s: %.1f°", lawName(m.other->law),
                    m.other->turnedDeg.back());
    }
    ui::terms({{turned, ImGui::GetStyleColorVec4(ImGuiCol_Text)}, {other, kOrange}});
  }
  ImGui::Separator();
  drawPlots(m, hidden);
}

void drawControls(ControlState& s, Widgets& widgets) {
  wrapped("law");
  for (ControlLaw law : {ControlLaw::Plain, ControlLaw::SignEta}) {
    const char* name = law == ControlLaw::Plain ? "plain" : "sign(η_e)";
    ui::sameLineIfFits(ui::radioButtonWidth(name));
    if (ImGui::RadioButton(name, s.law == law) && s.law != law) {
      s.law = law;
      widgets.changed = true;
    }
  }
  ui::sameLineIfFits(ui::radioButtonWidth("compare"));
  widgets.checkbox("compare", s.compare);
  widgets.triple("I1 I2 I3", "inertia", s.inertia.data(), kMinInertia, kMaxInertia, "%.2f");
  const int logarithmic = ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic;
  widgets.number("k", "k", s.k, 0.01, 10.0, "%.2f", logarithmic);
  if (s.kdPerAxis) {
    widgets.triple("K_d diag", "kd", s.kd.data(), 0.01, 10.0, "%.2f", logarithmic);
  } else {
    widgets.number("K_d (·1)", "kd", s.kd[0], 0.01, 10.0, "%.2f", logarithmic);
  }
  ui::sameLineIfFits(ui::radioButtonWidth("per axis"));
  const bool wasPerAxis = s.kdPerAxis;
  widgets.checkbox("per axis", s.kdPerAxis);
  if (s.kdPerAxis && !wasPerAxis) s.kd.fill(s.kd[0]);  // per axis starts from the scalar
  axisSliders("start axis", "start-axis", s.start.axis, widgets);
  widgets.angle("start angle", "start-angle", s.start.angleDeg, -360.0, 360.0);
  widgets.triple("start ω rad/s", "start-rates", s.startRates.data(), -1.0, 1.0, "%.2f");
  axisSliders("desired axis", "desired-axis", s.desired.axis, widgets);
  widgets.angle("desired angle", "desired-angle", s.desired.angleDeg, -360.0, 360.0);
  // The run stays within kMaxSteps: each of h and the duration limits the other's range. A
  // stiffer body or larger gains shorten the longest stable step, and h with it.
  const double longestStep = std::min(kMaxStep, longestStableStep(s));
  s.h = std::min(s.h, longestStep);
  widgets.number("h", "h", s.h, std::max(kMinStep, s.duration / kMaxSteps), longestStep, "%.4f s",
                 logarithmic);
  widgets.number("run", "duration", s.duration, 1.0, std::min(kMaxDuration, s.h * kMaxSteps),
                 "%.0f s");
  s.time = std::min(s.time, s.duration);
  widgets.number("t", "time", s.time, 0.0, s.duration, "%.2f s");
  ui::sameLineIfFits(ui::buttonWidth("t = 0"));
  if (ui::button("t = 0")) {
    s.time = 0.0;
    widgets.changed = true;
  }
}

}  // namespace gimbal::labs::control
