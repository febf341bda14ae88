#include "labs/gimbal/gimbal_panel.hpp"

#include <cmath>
#include <string>

#include "labs/gimbal/gimbal_conventions.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "scene/draw.hpp"
#include "scene/euler_gimbal.hpp"
#include "ui/sequence_picker.hpp"

namespace gimbal::labs::gimbal_lab {

using namespace gimbal::ui;

namespace {

// The other regular solution of the inverse problem (docs/math.md §1), in canonical
// ranges; at lock there is a whole family instead.
void secondSolution(const GimbalModel& model) {
  if (!model.solution.second) {
    ImGui::TextColored(kDim, "second solution: none at lock, a whole family instead");
    return;
  }
  const Eigen::Vector3d s = rad2deg(1.0) * *model.solution.second;
  ImGui::TextColored(kDim, "second solution: α = %.1f°   β = %.*f°   γ = %.1f°", printable(s[0], 1),
                     scene::middleDecimals(model), s[1], printable(s[2], 1));
}

void quaternionText(const char* label, const EulerParams& q) {
  const Eigen::Vector4d v = q.toVector();
  ImGui::Text("%s = (% .4f, % .4f, % .4f, % .4f)", label, printable(v[0]), printable(v[1]),
              printable(v[2]), printable(v[3]));
}

// q as the Hamilton product of the elemental turns (docs/math.md §3, composition), equal
// to the ε the robust extraction reads off R; for Z-X-Z also the notes' closed form.
void composition(const GimbalModel& model) {
  if (!ImGui::CollapsingHeader("composition: q as a product of turns")) return;
  std::string product = "q =";
  for (std::size_t i = 0; i < 3; ++i) {
    product += std::string(i ? " ⊗ " : " ") + "q" + kAxisNames[model.nested.axes[i]] + "(" +
               kAngleNames[model.writtenIndex[i]] + ")";
  }
  ImGui::Text("%s", product.c_str());
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string label = std::string("q") + kAxisNames[model.nested.axes[i]] + "(" +
                              scene::degreesText(model.nestedAngles[static_cast<int>(i)]) + ")";
    quaternionText(label.c_str(), model.factors[i]);
  }
  quaternionText("product, ε4 ≥ 0", model.product);
  if (model.sequence.name() == "ZXZ") {
    quaternionText("closed form (Z-X-Z)",
                   fromZXZ(model.angles[0], model.angles[1], model.angles[2]).canonical());
  }
  if (model.passive) ImGui::TextColored(kDim, "(that is ε of R; C = Rᵀ has its conjugate)");
}

}  // namespace

namespace {

// Apollo's two lamps, lit or dark, each with its one-line caption.
void apolloLamps(const GimbalModel& model) {
  const ApolloLamp lamp = apolloLamp(model.lockDistanceDeg);
  const bool proper = model.sequence.isProperEuler();
  const auto show = [](bool lit, const ImVec4& color, const char* name, const char* caption) {
    ui::lamp(name, lit, color);
    ImGui::SameLine();
    ImGui::TextColored(kDim, "%s", caption);
  };
  show(lamp != ApolloLamp::Dark, kWarn, "GIMBAL LOCK",
       proper ? "within 20° of 0°/180°" : "past 70°, 20° from lock");
  show(lamp == ApolloLamp::CoarseAlign, kBad, "COARSE ALIGN",
       proper ? "within 5° of 0°/180°" : "past 85°, 5° from lock");
  wrapped(kDim,
          "Apollo's inertial platform lit the lamp at 70° and forced a coarse align at 85°; the "
          "Luminary routine checked every 480 ms.");
}

}  // namespace

void drawReadout(const GimbalState& state, const GimbalModel& model, const PanelStyle& style,
                 Readouts hidden) {
  const EulerSequence& seq = model.sequence;
  ImGui::Text("sequence %s, %s", seq.name().c_str(),
              seq.intrinsic ? "intrinsic (moving axes)" : "extrinsic (fixed axes)");
  // Near lock β gets the digits that keep it from reading as the lock itself.
  const double distance = model.lockDistanceDeg;
  const int betaDigits = scene::middleDecimals(model);
  ImGui::Text("α = %.1f°   β = %.*f°   γ = %.1f°", state.alphaDeg, betaDigits, state.betaDeg,
              state.gammaDeg);
  secondSolution(model);
  ImGui::Separator();

  const bool locked = model.locked();
  const bool legend = locked && !(hidden & kLockLegend);
  ImGui::Text("%s", model.passive ? "passive C = Rᵀ   (v_body = C v_world)"
                                  : "active R   (v_world = R v_body)");
  // At lock, the singular form: the entries fixed by the lock (magenta) and those that
  // carry only the determined combination (cyan).
  if (ImGui::BeginTable("matrix", 3,
                        ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedSame |
                            ImGuiTableFlags_NoHostExtendX)) {
    for (int r = 0; r < 3; ++r) {
      ImGui::TableNextRow();
      for (int c = 0; c < 3; ++c) {
        ImGui::TableNextColumn();
        const ImVec4 color = !legend                   ? ImVec4(1, 1, 1, 1)
                             : model.fixedByLock(r, c) ? kPinned
                                                       : kCarrier;
        ImGui::TextColored(color, "% .4f", printable(model.shown(r, c)));
      }
    }
    ImGui::EndTable();
  }
  if (legend) {
    ImGui::TextColored(kPinned, "magenta: fixed by the lock");
    // Which combination the cyan entries carry is what "what is determined" asks.
    if (hidden & kDetermined) {
      ImGui::TextColored(kCarrier, "cyan: depend on one combination of α and γ");
    } else {
      ImGui::TextColored(kCarrier, "cyan: depend on %s only",
                         combinationSymbol(model.solution.combination));
    }
  } else if (locked) {
    hiddenUntilRevealed("which entries the lock fixes");
  }
  ImGui::Separator();

  if (hidden & kEulerParams) {
    hiddenUntilRevealed("ε and the extraction's branch");
  } else {
    const RobustExtraction& robust = model.extraction;
    const Eigen::Vector4d eps = robust.params.toVector();
    ImGui::Text("ε1 = % .4f   ε2 = % .4f", printable(eps[0]), printable(eps[1]));
    ImGui::Text("ε3 = % .4f   ε4 = % .4f", printable(eps[2]), printable(eps[3]));
    const int branch = static_cast<int>(robust.branch);
    ImGui::Text("robust extraction: largest 4εi² is 4ε%d² = %.3f", branch + 1,
                robust.candidates[branch]);
    ImGui::TextColored(kDim, "candidates 4εi²: %.3f  %.3f  %.3f  %.3f",
                       printable(robust.candidates[0], 3), printable(robust.candidates[1], 3),
                       printable(robust.candidates[2], 3), printable(robust.candidates[3], 3));
    composition(model);
  }
  ImGui::Separator();

  ImGui::Text("det[a1 a2 a3] = % .4f", printable(model.axes.det));
  const ApolloLamp lamp = apolloLamp(distance);
  const ImVec4 distanceColor = lamp == ApolloLamp::Dark         ? kGood
                               : lamp == ApolloLamp::GimbalLock ? kWarn
                                                                : kBad;
  ImGui::TextColored(distanceColor, "distance to lock: %.*f°", betaDigits, locked ? 0.0 : distance);
  if (model.nearLock()) {
    // The Euler rates are the body rates over det[a1 a2 a3] = ±cos β (±sin β, proper).
    const double factor = 1.0 / std::abs(model.axes.det);
    bigText(style, kWarn, "NEAR LOCK");
    ImGui::TextColored(kWarn, "1/%s β = %.0f: the Euler rates are ×%.0f here",
                       seq.isProperEuler() ? "sin" : "cos", factor, factor);
  }
  if (locked) {
    bigText(style, kPinned, "GIMBAL LOCK");
    if (hidden & kDetermined) {
      hiddenUntilRevealed("what α and γ still determine");
    } else {
      ImGui::TextColored(kPinned, "only %s is determined = %.1f°",
                         combinationSymbol(model.solution.combination),
                         printable(rad2deg(model.solution.combinationValue), 1));
      ImGui::TextColored(kDim, "one member of the family: α = %.1f°, γ = %.1f°",
                         printable(rad2deg(model.solution.angles[0]), 1),
                         printable(rad2deg(model.solution.angles[2]), 1));
    }
  }
  apolloLamps(model);
  if (hidden & kConventions) {
    hiddenUntilRevealed("the rotation in other tools");
  } else {
    drawConventions(model);
  }
}

void drawControls(GimbalState& state, Widgets& widgets) {
  ui::sequencePicker(state.sequence, state.alphaDeg, state.gammaDeg, widgets);
  widgets.angle("α", "alpha", state.alphaDeg, -180.0, 180.0);
  widgets.angle("β", "beta", state.betaDeg, -180.0, 180.0);
  widgets.angle("γ", "gamma", state.gammaDeg, -180.0, 180.0);
  widgets.snaps("β", state.betaDeg, {0, 25, 80, 90, -90});
  widgets.checkbox("passive matrix C = Rᵀ", state.passive);
}

}  // namespace gimbal::labs::gimbal_lab
