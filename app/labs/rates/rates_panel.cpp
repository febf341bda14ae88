#include "labs/rates/rates_panel.hpp"

#include <cmath>
#include <cstdio>

#include "core/kinematics.hpp"
#include "labs/rates/rates_colors.hpp"
#include "labs/rates/rates_state.hpp"
#include "ui/plot.hpp"
#include "ui/sequence_picker.hpp"

namespace gimbal::labs::rates {

using namespace gimbal::ui;

namespace {

const ImVec4 kAlphaColor{1.00f, 0.40f, 0.35f, 1.0f};
const ImVec4 kBetaColor{0.45f, 0.90f, 0.40f, 1.0f};
const ImVec4 kGammaColor{0.40f, 0.65f, 1.00f, 1.0f};
const ImVec4 kEpsColors[4] = {kAlphaColor, kBetaColor, kGammaColor, {0.95f, 0.95f, 0.95f, 1.0f}};
// The ghosts' colours in the scene.
const ImVec4 kRk4Text{kRk4Color.x(), kRk4Color.y(), kRk4Color.z(), kRk4Color.w()};
const ImVec4 kEulerText{kEulerColor.x(), kEulerColor.y(), kEulerColor.z(), kEulerColor.w()};
const ImVec4 kAxisAngleText{kAxisAngleColor.x(), kAxisAngleColor.y(), kAxisAngleColor.z(),
                            kAxisAngleColor.w()};
const ImVec4 kLockSpan{1.00f, 0.10f, 0.90f, 0.30f};

// As wide as the sidebar, this tall (at uiUnit() 1).
const ImVec2 kPlotSize{0, 118};

PlotOptions timePlot(const char* title, const RatesRun& run, const RateSample& sample) {
  PlotOptions o;
  o.title = title;
  o.size = kPlotSize;
  o.cursorX = sample.t;
  for (const RatesRun::Interval& i : run.nearLock()) o.spans.push_back({i.from, i.to, kLockSpan});
  return o;
}

void ratesLine(const RateSample& sample) {
  if (!sample.referenceRates) {
    wrapped(kPinned, "the Euler rates do not exist: gimbal lock");
    return;
  }
  const Eigen::Vector3d r = rad2deg(1.0) * *sample.referenceRates;
  // d/dt rather than a dot: ImGui draws a combining dot at one height, inside a tall β.
  wrapped("dα/dt = %.1f   dβ/dt = %.1f   dγ/dt = %.1f °/s", printable(r[0], 1), printable(r[1], 1),
          printable(r[2], 1));
}

// The rate matrix at the reference's attitude (core rateMatrix): body ω = E·(α̇, β̇, γ̇),
// its determinant, and E⁻¹, which the Euler rates are, with the entries that carry
// 1/det E in the warning colours once they pass 2 and 10.
void rateMatrixSection(const RatesState& state, const RateSample& sample, Readouts hidden) {
  ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
  if (!ui::collapsingHeader("the rate matrix: ω = E·(dα/dt, dβ/dt, dγ/dt)")) return;
  const Eigen::Matrix3d E = rateMatrix(state.sequence, sample.referenceEuler.angles);
  const double det = E.determinant();
  numberTable("E", E, 4);
  // ±cos β (Tait–Bryan) or ±sin β (proper Euler), the sign the sequence's.
  const bool proper = state.sequence.isProperEuler();
  const double beta = sample.referenceEuler.angles[1];
  const double trig = proper ? std::sin(beta) : std::cos(beta);
  const char* sign = std::abs(trig) < 1e-12 || det * trig > 0 ? "" : "−";
  wrapped("det E = %.4f = %s%s β", printable(det), sign, proper ? "sin" : "cos");
  if (hidden & kLockFactor) {
    hiddenUntilRevealed("E⁻¹, the Euler rates' matrix");
    return;
  }
  if (sample.referenceAtLock()) {
    wrapped(kPinned, "det E = 0: E has no inverse, the Euler rates do not exist");
    return;
  }
  wrapped("(dα/dt, dβ/dt, dγ/dt) = E⁻¹·ω, E⁻¹ =");
  const Eigen::Matrix3d inverse = E.inverse();
  numberTable("E inverse", inverse, 2, [&](Eigen::Index r, Eigen::Index c) {
    const double size = std::abs(inverse(r, c));
    return size > 10 ? kBad : size > 2 ? kWarn : ImVec4(1, 1, 1, 1);
  });
  wrapped(kDim,
          "entries with 1/det E in them grow without bound near lock (coloured past 2, then 10)");
}

// An integration's name in its colour and how far off it is: a pair of a row's terms.
std::vector<ui::Term> errorTerms(const char* what, double deg, const ImVec4& color) {
  char value[32];
  std::snprintf(value, sizeof value, deg < 1e-3 ? "%.1e°" : "%.3f°", deg);
  return {{what, color}, {value, deg > 1.0 ? kBad : ImVec4(1, 1, 1, 1)}};
}

}  // namespace

void drawReadout(const RatesState& state, const RateSample& sample, const RatesRun& run,
                 const PanelStyle&, Readouts hidden) {
  wrapped("t = %.2f s of %.0f s,  h = %.0f ms", sample.t, state.duration,
          1000.0 * state.stepSeconds);
  const Eigen::Vector3d euler = rad2deg(1.0) * sample.referenceEuler.angles;
  wrapped(kDim, "reference %s: α = %.1f°  β = %.3f°  γ = %.1f°", state.sequence.name().c_str(),
          printable(euler[0], 1), euler[1], printable(euler[2], 1));
  // The Euler rates carry 1/|det[a1 a2 a3]|: 1/|cos β| (Tait–Bryan) or 1/|sin β| (proper
  // Euler), which is 1/sin of the distance to lock either way.
  const double distance = rad2deg(sample.referenceEuler.distanceToLock);
  const ImVec4 lockColor = distance > 20 ? kGood : distance > 1 ? kWarn : kBad;
  char factor[32] = "unbounded";
  if (sample.referenceEuler.distanceToLock > 0.0) {
    std::snprintf(factor, sizeof factor, "%.1f",
                  1.0 / std::sin(sample.referenceEuler.distanceToLock));
  }
  if (hidden & kLockFactor) {
    hiddenUntilRevealed("the factor the Euler rates carry");
  } else {
    wrapped(lockColor, "1/%s β = %s   (%.3f° from lock)",
            state.sequence.isProperEuler() ? "sin" : "cos", factor, distance);
  }
  ratesLine(sample);
  rateMatrixSection(state, sample, hidden);
  wrapped("|dq/dt| = %.4f /s = |ω|/2, bounded",
          quaternionRate(sample.reference, comparisonOf(state).omega).norm());
  if (hidden & kErrors) {
    hiddenUntilRevealed("the integrations' errors");
  } else {
    std::vector<ui::Term> row = errorTerms("off: quaternion RK4", sample.errRk4Deg, kRk4Text);
    for (ui::Term& t : errorTerms("Euler-angle RK4", sample.errEulerDeg, kEulerText))
      row.push_back(std::move(t));
    ui::terms(row);
    row = errorTerms("axis-angle RK4", sample.errAxisAngleDeg, kAxisAngleText);
    char at[32];
    std::snprintf(at, sizeof at, "at φ = %.1f°", rad2deg(sample.angleIntegrated));
    row.push_back({at, kDim});
    ui::terms(row);
    wrapped(kDim, "its rates da/dt = ½[a× − cot(φ/2) a×a×]ω, dφ/dt = aᵀω have no value at φ = 0");
  }
  if (sample.eulerFailedAt && !(hidden & kErrors)) {
    wrapped(kBad, "Euler RK4 stopped at t = %.2f s: a stage hit the lock",
            static_cast<double>(*sample.eulerFailedAt) * state.stepSeconds);
  }
  if (sample.axisAngleFailedAt && !(hidden & kErrors)) {
    wrapped(kBad, "axis-angle RK4 stopped at t = %.2f s: a stage hit φ = 0",
            static_cast<double>(*sample.axisAngleFailedAt) * state.stepSeconds);
  }

  const RatesRun::Series& s = run.series();
  PlotOptions rates = timePlot("Euler rates, °/s", run, sample);
  rates.logY = true;
  rates.yMin = 1e-2;
  plot(rates, s.t,
       {{"|dα/dt|", kAlphaColor, &s.alphaRate},
        {"|dβ/dt|", kBetaColor, &s.betaRate},
        {"|dγ/dt|", kGammaColor, &s.gammaRate}});
  PlotOptions eps = timePlot("ε of the reference", run, sample);
  eps.yMin = -1.0;
  eps.yMax = 1.0;
  plot(eps, s.t,
       {{"ε1", kEpsColors[0], &s.eps[0]},
        {"ε2", kEpsColors[1], &s.eps[1]},
        {"ε3", kEpsColors[2], &s.eps[2]},
        {"ε4", kEpsColors[3], &s.eps[3]}});
  if (!(hidden & kErrors)) {
    PlotOptions errors = timePlot("error, °", run, sample);
    errors.logY = true;
    errors.yMin = 1e-12;
    errors.yMax = 1e3;
    plot(errors, s.t,
         {{"quaternion RK4", kRk4Text, &s.errRk4Deg},
          {"Euler RK4", kEulerText, &s.errEulerDeg},
          {"axis-angle RK4", kAxisAngleText, &s.errAxisAngleDeg}});
  }

  // The table of docs/math.md §4, from the core.
  if (hidden & kLockFactor) return;
  wrapped(kDim, "dα/dt for r = 1 rad/s, γ = 45° (Z-Y-X), rad/s:");
  std::string row;
  for (const AlphaRateRow& r : lessonAlphaRateTable()) {
    char cell[48];
    std::snprintf(cell, sizeof cell, "%s%g°: %.*f", row.empty() ? "β " : ",  ", r.betaDeg,
                  r.alphaDot < 1     ? 2
                  : r.alphaDot < 100 ? 1
                                     : 0,
                  r.alphaDot);
    row += cell;
  }
  wrapped(kDim, "%s", row.c_str());
}

void drawControls(RatesState& state, Widgets& widgets) {
  wrapped("body rates ω");
  widgets.number("p", "p", state.omegaDegPerS[0], -90.0, 90.0, "%.2f °/s");
  widgets.number("q", "q", state.omegaDegPerS[1], -90.0, 90.0, "%.2f °/s");
  widgets.number("r", "r", state.omegaDegPerS[2], -90.0, 90.0, "%.2f °/s");
  wrapped("start");
  ui::sameLineIfFits(100 * uiUnit());  // the picker's combo
  ui::sequencePicker(state.sequence, state.startDeg[0], state.startDeg[2], widgets);
  widgets.angle("α₀", "start-alpha", state.startDeg[0], -180.0, 180.0);
  widgets.angle("β₀", "start-beta", state.startDeg[1], -180.0, 180.0);
  widgets.angle("γ₀", "start-gamma", state.startDeg[2], -180.0, 180.0);
  double stepMs = 1000.0 * state.stepSeconds;
  widgets.number("step h", "step", stepMs, 1.0, 100.0, "%.0f ms",
                 ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
  state.stepSeconds = stepMs / 1000.0;
  widgets.number("duration", "duration", state.duration, 1.0, 120.0, "%.0f s");
  widgets.number("time", "time", state.time, 0.0, state.duration, "%.2f s");
  widgets.number("speed", "speed", state.speed, 0.1, 10.0, "×%.1f",
                 ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_Logarithmic);
}

}  // namespace gimbal::labs::rates
