#include "labs/gimbal/gimbal_panel.hpp"

#include <cmath>
#include <string>

#include "core/turns.hpp"
#include "labs/gimbal/gimbal_conventions.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "scene/draw.hpp"
#include "scene/euler_gimbal.hpp"
#include "scene/turns_overlay.hpp"
#include "ui/sequence_picker.hpp"

namespace gimbal::labs::gimbal_lab {

using namespace gimbal::ui;

namespace {

const ImVec4 kPlainText{1.0f, 1.0f, 1.0f, 1.0f};

// The other regular solution of the inverse problem (docs/math.md §1), in canonical
// ranges; at lock there is a whole family instead.
void secondSolution(const GimbalModel& model) {
  if (!model.solution.second) {
    wrapped(kDim, "second solution: none at lock, a whole family instead");
    return;
  }
  const Eigen::Vector3d s = rad2deg(1.0) * *model.solution.second;
  wrapped(kDim, "second solution: α = %.1f°   β = %.*f°   γ = %.1f°", printable(s[0], 1),
          scene::middleDecimals(model), s[1], printable(s[2], 1));
}

void quaternionText(const char* label, const EulerParams& q) {
  const Eigen::Vector4d v = q.toVector();
  wrapped("%s = (% .4f, % .4f, % .4f, % .4f)", label, printable(v[0]), printable(v[1]),
          printable(v[2]), printable(v[3]));
}

// q as the Hamilton product of the elemental turns (docs/math.md §3, composition), equal
// to the ε the robust extraction reads off R; for Z-X-Z also the notes' closed form.
void composition(const GimbalModel& model) {
  if (!ui::collapsingHeader("composition: q as a product of turns")) return;
  std::string product = "q =";
  for (std::size_t i = 0; i < 3; ++i) {
    product += std::string(i ? " ⊗ " : " ") + "q" + kAxisNames[model.nested.axes[i]] + "(" +
               kAngleNames[model.writtenIndex[i]] + ")";
  }
  wrapped("%s", product.c_str());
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
  if (model.passive) wrapped(kDim, "(that is ε of R; C = Rᵀ has its conjugate)");
}

// The factors of the turns made so far, in the order they multiply (the later turn on the
// right for intrinsic sequences, on the left for extrinsic ones), joined by `times`:
// "Rz(α)·Ry(β)" with symbols, "Rz(30.0°)·Ry(8.0°)" with the angles turned.
std::string factorsText(const SequenceTurns& t, int count, const char* letter, const char* times,
                        const Eigen::Vector3d* turned = nullptr) {
  std::string text;
  for (int n = 0; n < count; ++n) {
    const int i = t.sequence.intrinsic ? n : count - 1 - n;
    static const char* const kLower[3] = {"x", "y", "z"};
    const std::string angle = turned ? scene::degreesText((*turned)[i]) : kAngleNames[i];
    text += std::string(n ? times : "") + letter +
            kLower[t.sequence.axes[static_cast<std::size_t>(i)]] + "(" + angle + ")";
  }
  return text;
}

// The step-through (core/turns.hpp): the rotation after the turns made, as a product of its
// factors, its matrix, its quaternion, and the last factor's product written with the
// notes' Q and Q̄ (docs/math.md §3, composition); at lock, before turn 3, what the lock does
// to the turns.
void turnByTurn(const GimbalState& state, const GimbalModel& model, Readouts hidden) {
  const double made = state.turns;
  const int whole = static_cast<int>(std::floor(made));
  const int count = std::min(3, static_cast<int>(std::ceil(made)));  // factors with an angle
  if (made == whole) {
    wrapped(kQuestion, "turn by turn: %d of 3 turns made (T: one more)", whole);
  } else {
    wrapped(kQuestion, "turn by turn: %d of 3 made, turn %d at %.0f %%", whole, whole + 1,
            100.0 * (made - whole));
  }
  // The turns made as a sequence of their own: the later angles zero, the current one the
  // fraction through, so its products after `count` turns are the partial ones.
  const Eigen::Vector3d turned = anglesAfterTurns(model.angles, made);
  const SequenceTurns partial = SequenceTurns::of(model.sequence, turned);
  if (count == 0) {
    wrapped("no turn made: R = 1, q = (0, 0, 0, 1)");
  } else {
    wrapped("R = %s = %s", factorsText(partial, count, "R", "·").c_str(),
            factorsText(partial, count, "R", "·", &turned).c_str());
  }
  numberTable("partial R", partial.after[static_cast<std::size_t>(count)], 4);
  const EulerParams& q = partial.productAfter[static_cast<std::size_t>(count)];
  if (count > 0) {
    wrapped("q = %s", factorsText(partial, count, "q", " ⊗ ").c_str());
    quaternionText("  ", q);
  }
  if (count >= 2) {
    // The last factor's product: A ⊗ B = Q(B)·A = Q̄(A)·B.
    const int last = count - 1;
    const EulerParams& so_far = partial.productAfter[static_cast<std::size_t>(last)];
    const EulerParams& factor = partial.factor[static_cast<std::size_t>(last)];
    const bool intrinsic = model.sequence.intrinsic;
    const EulerParams& left = intrinsic ? so_far : factor;
    const EulerParams& right = intrinsic ? factor : so_far;
    const std::string p = "P" + std::to_string(last);
    const std::string f = "q" + std::to_string(last + 1);
    const std::string a = intrinsic ? p : f, b = intrinsic ? f : p;
    ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
    if (ui::collapsingHeader("the last product as the notes' matrices")) {
      wrapped(kDim, "%s: the turns before, %s: turn %d", p.c_str(), f.c_str(), count);
      textWithBars(a + " ⊗ " + b + " = Q(" + b + ")·" + a + " = Q̄(" + a + ")·" + b);
      wrapped("Q(%s) =", b.c_str());
      numberTable("Q", compositionQ(right), 3);
      textWithBars("Q̄(" + a + ") =");
      numberTable("Qbar", compositionQbar(left), 3);
    }
  }
  if (model.locked() && whole >= 2) {
    if (hidden & kTurnLock) {
      hiddenUntilRevealed("where turn 3's axis lies");
    } else if (hidden & kDetermined) {
      wrapped(kPinned, "turn 3's axis lies on turn 1's: turns 1 and 3 act as one");
    } else {
      wrapped(kPinned, "turn 3's axis lies on turn 1's: turns 1 and 3 act as one, only %s counts",
              combinationSymbol(model.solution.combination));
    }
  }
  ImGui::Separator();
}

// Euler's theorem on the numbers (docs/math.md §3): the axis a is R's eigenvector of
// eigenvalue 1, and trace R = 1 + 2 cos φ.
void eulerTheorem(const GimbalModel& model) {
  const EulerParams::AxisAngle aa = model.product.toAxisAngle();
  const Eigen::Vector3d& a = aa.axis;
  const Eigen::Vector3d Ra = model.R * a;
  wrapped("Euler's theorem: R is one turn of φ = %.1f° about a", rad2deg(aa.angle));
  wrapped("a   = (% .4f, % .4f, % .4f)", printable(a[0]), printable(a[1]), printable(a[2]));
  wrapped("R·a = (% .4f, % .4f, % .4f) = a", printable(Ra[0]), printable(Ra[1]), printable(Ra[2]));
  wrapped("trace R = %.4f = 1 + 2 cos φ = %.4f", printable(model.R.trace()),
          printable(1.0 + 2.0 * std::cos(aa.angle)));
  ImGui::Separator();
}

// Active and passive side by side (docs/math.md, conventions, and §3's passive version):
// R and C = Rᵀ, the entry of each whose η term flips sign between the two notes, the
// differences each notes' trace formula reads (indices swapped, the same numbers), and at a
// half turn (η = 0) eq. 6's reading and the branch the robust extraction takes.
void activeAndPassive(const GimbalModel& model) {
  const Eigen::Matrix3d& R = model.R;
  const Eigen::Matrix3d C = R.transpose();
  const RobustExtraction& ex = model.extraction;  // of C, shown
  const Eigen::Vector3d& e = ex.params.eps;
  const double eta = ex.params.eta;
  ImGui::BeginGroup();
  wrapped("active R");
  numberTable("R beside C", R, 3);
  ImGui::EndGroup();
  ui::sameLineIfFits(ImGui::GetItemRectSize().x);  // C's group is as wide as R's
  ImGui::BeginGroup();
  wrapped("passive C = Rᵀ");
  numberTable("C beside R", C, 3);
  ImGui::EndGroup();
  wrapped(kDim,
          "the η terms change sign between the notes: r23 = 2(ε2ε3 − ηε1) = %.3f, c23 = "
          "2(ε2ε3 + ηε1) = %.3f",
          printable(R(1, 2), 3), printable(C(1, 2), 3));
  const Eigen::Vector3d fromR(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  const Eigen::Vector3d fromC(C(1, 2) - C(2, 1), C(2, 0) - C(0, 2), C(0, 1) - C(1, 0));
  wrapped(kPlainText, "4ηε from R: (r32 − r23, r13 − r31, r21 − r12) = (%.3f, %.3f, %.3f)",
          printable(fromR[0], 3), printable(fromR[1], 3), printable(fromR[2], 3));
  wrapped(kPlainText, "4ηε from C: (c23 − c32, c31 − c13, c12 − c21) = (%.3f, %.3f, %.3f)",
          printable(fromC[0], 3), printable(fromC[1], 3), printable(fromC[2], 3));
  if (std::abs(eta) > 1e-9) return;
  // A half turn: the differences vanish and the trace formulas would divide by η = 0.
  wrapped(kWarn,
          "a half turn: η = 0, so C = −1 + 2εεᵀ (eq. 6) and |εi| = √(½(Cii + 1)) = (%.3f, %.3f, "
          "%.3f); the robust extraction takes branch ε%d and reads the signs off the "
          "off-diagonal entries: ε = (%.3f, %.3f, %.3f, %.3f)",
          std::sqrt(std::max(0.0, 0.5 * (C(0, 0) + 1))),
          std::sqrt(std::max(0.0, 0.5 * (C(1, 1) + 1))),
          std::sqrt(std::max(0.0, 0.5 * (C(2, 2) + 1))), static_cast<int>(ex.branch) + 1,
          printable(e[0], 3), printable(e[1], 3), printable(e[2], 3), printable(eta, 3));
}

}  // namespace

namespace {

// Apollo's two lamps, lit or dark, each with its one-line caption.
void apolloLamps(const GimbalModel& model) {
  const ApolloLamp lamp = apolloLamp(model.lockDistanceDeg);
  const bool proper = model.sequence.isProperEuler();
  const auto show = [](bool lit, const ImVec4& color, const char* name, const char* caption) {
    ui::lamp(name, lit, color);
    ui::sameLineIfFits(ImGui::CalcTextSize(caption).x);
    wrapped(kDim, "%s", caption);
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
  if (state.turns < kAllTurns) turnByTurn(state, model, hidden);
  if (state.eulerAxis && state.turns >= kAllTurns) eulerTheorem(model);
  const EulerSequence& seq = model.sequence;
  wrapped("sequence %s, %s", seq.name().c_str(),
          seq.intrinsic ? "intrinsic (moving axes)" : "extrinsic (fixed axes)");
  // Near lock β gets the digits that keep it from reading as the lock itself.
  const double distance = model.lockDistanceDeg;
  const int betaDigits = scene::middleDecimals(model);
  wrapped("α = %.1f°   β = %.*f°   γ = %.1f°", state.alphaDeg, betaDigits, state.betaDeg,
          state.gammaDeg);
  secondSolution(model);
  ImGui::Separator();

  const bool locked = model.locked();
  const bool legend = locked && !(hidden & kLockLegend);
  wrapped("%s", model.passive ? "passive C = Rᵀ   (v_body = C v_world)"
                              : "active R   (v_world = R v_body)");
  // At lock, the singular form: the entries fixed by the lock (magenta) and those that
  // carry only the determined combination (cyan).
  numberTable("matrix", model.shown, 4, [&](Eigen::Index r, Eigen::Index c) {
    return !legend ? ImVec4(1, 1, 1, 1) : model.fixedByLock(r, c) ? kPinned : kCarrier;
  });
  if (legend) {
    wrapped(kPinned, "magenta: fixed by the lock");
    // Which combination the cyan entries carry is what "what is determined" asks.
    if (hidden & kDetermined) {
      wrapped(kCarrier, "cyan: depend on one combination of α and γ");
    } else {
      wrapped(kCarrier, "cyan: depend on %s only", combinationSymbol(model.solution.combination));
    }
  } else if (locked) {
    hiddenUntilRevealed("which entries the lock fixes");
  }
  if (model.passive) activeAndPassive(model);
  ImGui::Separator();

  if (hidden & kEulerParams) {
    hiddenUntilRevealed("ε and the extraction's branch");
  } else {
    const RobustExtraction& robust = model.extraction;
    const Eigen::Vector4d eps = robust.params.toVector();
    wrapped("ε1 = % .4f   ε2 = % .4f", printable(eps[0]), printable(eps[1]));
    wrapped("ε3 = % .4f   ε4 = % .4f", printable(eps[2]), printable(eps[3]));
    const int branch = static_cast<int>(robust.branch);
    wrapped("robust extraction: largest 4εi² is 4ε%d² = %.3f", branch + 1,
            robust.candidates[branch]);
    wrapped(kDim, "candidates 4εi²: %.3f  %.3f  %.3f  %.3f", printable(robust.candidates[0], 3),
            printable(robust.candidates[1], 3), printable(robust.candidates[2], 3),
            printable(robust.candidates[3], 3));
    composition(model);
  }
  ImGui::Separator();

  wrapped("det[a1 a2 a3] = % .4f", printable(model.axes.det));
  const ApolloLamp lamp = apolloLamp(distance);
  const ImVec4 distanceColor = lamp == ApolloLamp::Dark         ? kGood
                               : lamp == ApolloLamp::GimbalLock ? kWarn
                                                                : kBad;
  wrapped(distanceColor, "distance to lock: %.*f°", betaDigits, locked ? 0.0 : distance);
  if (model.nearLock()) {
    // The Euler rates are the body rates over det[a1 a2 a3] = ±cos β (±sin β, proper).
    const double factor = 1.0 / std::abs(model.axes.det);
    bigText(style, kWarn, "NEAR LOCK");
    wrapped(kWarn, "1/%s β = %.0f: the Euler rates are ×%.0f here",
            seq.isProperEuler() ? "sin" : "cos", factor, factor);
  }
  if (locked) {
    bigText(style, kPinned, "GIMBAL LOCK");
    if (hidden & kDetermined) {
      hiddenUntilRevealed("what α and γ still determine");
    } else {
      wrapped(kPinned, "only %s is determined = %.1f°",
              combinationSymbol(model.solution.combination),
              printable(rad2deg(model.solution.combinationValue), 1));
      wrapped(kDim, "one member of the family: α = %.1f°, γ = %.1f°",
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
  widgets.checkbox("Euler's axis (E)", state.eulerAxis);
  widgets.number("turns made", "turns", state.turns, 0.0, kAllTurns, "%.2f");
  widgets.choices("turn by turn", state.turns, {{"none", 0}, {"1", 1}, {"2", 2}, {"all 3", 3}});
}

}  // namespace gimbal::labs::gimbal_lab
