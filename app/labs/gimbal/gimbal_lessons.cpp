// The gimbal lab's lesson steps: β = ±90° and the singular matrix (Euler angles), the
// worked example and half a turn (Euler parameters), and the traps between tools
// (docs/conventions.md). Each sets up the scene, asks its question and answers it from the
// live model.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/conventions.hpp"
#include "core/matrix.hpp"
#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gimbal/gimbal_model.hpp"
#include "labs/gimbal/gimbal_panel.hpp"
#include "labs/gimbal/gimbal_state.hpp"

namespace gimbal::labs::gimbal_lab {

namespace {

using namespace gimbal::ui;

void gimbalAt(AppState& s, const char* sequence, double a, double b, double c) {
  s.lab = GimbalLab::kName;
  s.camera.reset();
  s.section<GimbalState>().sequence = *EulerSequence::parse(sequence);
  s.section<GimbalState>().alphaDeg = a;
  s.section<GimbalState>().betaDeg = b;
  s.section<GimbalState>().gammaDeg = c;
  s.section<GimbalState>().passive = false;
}

// A slider that moves α by its value and γ by `gammaSign` times it ("together": +1,
// "opposite": −1), from where the step began; returns whether it moved them.
bool pairSlider(const char* label, GimbalState& s, double& last, double gammaSign) {
  double value = last;
  const double min = -90.0, max = 90.0;
  ImGui::SetNextItemWidth(260 * uiUnit());
  if (!ImGui::SliderScalar(label, ImGuiDataType_Double, &value, &min, &max, "%+.1f°")) {
    return false;
  }
  s.alphaDeg += value - last;
  s.gammaDeg += gammaSign * (value - last);
  last = value;
  return true;
}

// R's entries as the lessons print them: −0.0000 is 0.0000.
std::string matrixText(const Eigen::Matrix3d& R) {
  std::string text = "[";
  char entry[16];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      std::snprintf(entry, sizeof entry, "%s%.3f", c ? " " : r ? "; " : "", printable(R(r, c), 3));
      text += entry;
    }
  }
  return text + "]";
}

void lockAnswer(const GimbalState& s, const GimbalModel& m) {
  const double together =
      (matrixWithOffsets(s.sequence, anglesDeg(s), 30.0, 30.0) - m.R).cwiseAbs().maxCoeff();
  const double opposite =
      (matrixWithOffsets(s.sequence, anglesDeg(s), 30.0, -30.0) - m.R).cwiseAbs().maxCoeff();
  wrapped(kAnswer,
          "Moving α and γ by +30° together changes R by at most %.4f; moving them "
          "opposite ways (+30°, −30°) changes it by at most %.4f.",
          printable(together), printable(opposite));
  if (!m.locked()) {
    wrapped(kFail, "β is not at lock now (distance %.1f°): all three angles matter.",
            m.lockDistanceDeg);
    return;
  }
  const bool difference = m.solution.combination == LockCombination::AlphaMinusGamma;
  wrapped(kAnswer, "Only %s is determined: %.1f°. %s", combinationSymbol(m.solution.combination),
          printable(rad2deg(m.solution.combinationValue), 1),
          difference ? "The same change to α and γ keeps α−γ, so \"together\" leaves the body "
                       "still and \"opposite\" turns it."
                     : "Opposite changes keep α+γ, so \"opposite\" leaves the body still and "
                       "\"together\" turns it.");
}

void matrixAnswer(const GimbalModel& m) {
  if (!m.locked()) {
    wrapped(kFail,
            "β is not at lock now (distance %.1f°): every entry of R depends on all three angles.",
            m.lockDistanceDeg);
    return;
  }
  std::string fixed, carriers;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      std::string& list = m.fixedByLock(r, c) ? fixed : carriers;
      list += (list.empty() ? "r" : ", r") + std::to_string(r + 1) + std::to_string(c + 1);
    }
  }
  wrapped(kAnswer,
          "%s hold only 0 and ±1: they depend on β alone (magenta in the panel). %s are ±cos "
          "and ±sin of one angle, %s (cyan). R now: %s.",
          fixed.c_str(), carriers.c_str(), combinationSymbol(m.solution.combination),
          matrixText(m.shown).c_str());
  wrapped(kAnswer,
          "det[a1 a2 a3] = %.4f: the three gimbal axes lie in one plane, so one "
          "direction of rotation cannot be reached at all.",
          printable(m.axes.det));
}

void branchAnswer(const Eigen::Matrix3d& R, const char* what) {
  const RobustExtraction robust = fromActiveRobust(R);
  const Eigen::Vector4d eps = robust.params.toVector();
  const Eigen::Vector4d& c = robust.candidates;
  const int b = static_cast<int>(robust.branch);
  wrapped(kAnswer, "%s: ε = (%.4f, %.4f, %.4f, %.4f).", what, printable(eps[0]), printable(eps[1]),
          printable(eps[2]), printable(eps[3]));
  wrapped(kAnswer,
          "Candidates 4εi² = %.4f, %.4f, %.4f, %.4f: the largest is 4ε%d², so the branch "
          "divides by 4ε%d = %.4f, never by a small number (Σεi² = 1 makes the largest |εi| "
          "at least ½).",
          printable(c[0]), printable(c[1]), printable(c[2]), printable(c[3]), b + 1, b + 1,
          4.0 * std::abs(eps[b]));
}

// The slide's rounded matrix of the worked example (docs/math.md §3).
Eigen::Matrix3d slideMatrix() {
  Eigen::Matrix3d slide;
  slide << 1, 0, 0, 0, 0.5, -0.87, 0, 0.87, 0.5;
  return slide;
}

void workedExampleAnswer(const GimbalModel& m) {
  const Eigen::Matrix3d slide = slideMatrix();
  wrapped(kAnswer,
          "The slide's entries are rounded, so its matrix is off orthonormal by %.4f (max "
          "|RᵀR − 1|). Like `gimbal-lab convert`, take the nearest rotation (the polar "
          "decomposition) first.",
          orthonormalityError(slide));
  branchAnswer(nearestRotation(slide), "The nearest rotation");
  const Eigen::Vector4d exact = m.extraction.params.toVector();
  wrapped(kAnswer, "The exact 60° turn of the scene: ε = (%.4f, %.4f, %.4f, %.4f).",
          printable(exact[0]), printable(exact[1]), printable(exact[2]), printable(exact[3]));
}

void halfTurnAnswer(const GimbalModel& m) {
  const Eigen::Matrix3d& R = m.R;
  const double onePlusTrace = 1.0 + R.trace();
  const Eigen::Vector4d naive = fromActiveTrace(R).toVector();
  if (naive.allFinite()) {
    wrapped(kFail,
            "1 + r11 + r22 + r33 = %.4f, and the trace formula gives ε = (%.4f, %.4f, "
            "%.4f, %.4f).",
            printable(onePlusTrace), printable(naive[0]), printable(naive[1]), printable(naive[2]),
            printable(naive[3]));
  } else {
    wrapped(kFail,
            "1 + r11 + r22 + r33 = %.4f, so ε4 = ½√(1 + r11 + r22 + r33) = 0 and the trace "
            "formula ε1 = (r32 − r23)/(4ε4) divides by 4ε4 = 0: division by zero, no number.",
            printable(onePlusTrace));
  }
  branchAnswer(R, "Robust extraction");
}

// How far apart two rotations are: the angle of the turn from one to the other, degrees.
double degreesBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return rad2deg(fromActive(A.transpose() * B).toAxisAngle().angle);
}

ToolExpression eigenEulerAnglesOf(const std::vector<ToolExpression>& tools) {
  for (const ToolExpression& t : tools)
    if (t.tool == "eigen_euler_angles") return t;
  return {};
}

// The five traps of docs/conventions.md, each with the live rotation's own numbers.
void trapsAnswer(const GimbalModel& m) {
  const EulerSequence& seq = m.sequence;
  const Eigen::Vector3d d = rad2deg(1.0) * m.angles;

  // The singularity: the sign of β picks the combination, and rounding picks the member.
  if (m.locked()) {
    wrapped(kAnswer,
            "At the lock only %s = %.1f° is determined, and the sign of β chose which sum: "
            "α−γ at one lock, α+γ at the other. cos 90° is %.3g in floating point, not 0, so "
            "which member of the family a library returns, and at ±180° even its sign, turns "
            "on the last bits of R: Gimbal Lab shows α = %.1f°, γ = %.1f°.",
            combinationSymbol(m.solution.combination), rad2deg(m.solution.combinationValue),
            std::cos(kPi / 2), rad2deg(m.solution.angles[0]), rad2deg(m.solution.angles[2]));
  } else {
    wrapped(kFail, "β is %.1f° from the lock now: put it back to see the singular case.",
            distanceToLockDegrees(seq, m.angles[1]));
  }

  // Intrinsic against extrinsic: the case of the letters, and the twin.
  const EulerSequence flipped{seq.axes, !seq.intrinsic};
  const EulerSequence twin = seq.intrinsic
                                 ? EulerSequence{{seq.axes[2], seq.axes[1], seq.axes[0]}, false}
                                 : seq.toIntrinsic();
  wrapped(kAnswer,
          "scipy's '%s' [%.0f, %.0f, %.0f] is this R, and so is '%s' [%.0f, %.0f, %.0f]. "
          "'%s' with the same angles, only the case changed, is another rotation, %.1f° away.",
          seq.name().c_str(), d[0], d[1], d[2], twin.name().c_str(), d[2], d[1], d[0],
          flipped.name().c_str(), degreesBetween(m.R, eulerToMatrix(flipped, m.angles)));

  // Eigen's ranges: its first angle is never negative, so a triple with a negative first
  // angle (and β kept off the lock) always comes back as another one.
  const Eigen::Vector3d negativeFirst(-std::abs(m.angles[0]) - deg2rad(10),
                                      m.angles[1] / 3 + deg2rad(20), m.angles[2]);
  const ToolExpression eigenHere = eigenEulerAnglesOf(eulerEquivalents(seq, m.angles, m.R));
  const ToolExpression eigenThere =
      eigenEulerAnglesOf(eulerEquivalents(seq, negativeFirst, eulerToMatrix(seq, negativeFirst)));
  if (eigenHere.returns && eigenThere.returns) {
    const Eigen::Vector3d here = rad2deg(1.0) * *eigenHere.returns;
    // Both triples in the order Eigen's axes are given: the intrinsic twin's.
    const Eigen::Vector3d given =
        rad2deg(1.0) * (seq.intrinsic ? negativeFirst : Eigen::Vector3d(negativeFirst.reverse()));
    const Eigen::Vector3d there = rad2deg(1.0) * *eigenThere.returns;
    wrapped(kAnswer,
            "Eigen's %s returns (%.1f°, %.1f°, %.1f°) here%s. It keeps its first angle in "
            "[0°, 180°]: (%.1f°, %.1f°, %.1f°) comes back as (%.1f°, %.1f°, %.1f°), another "
            "triple for the same R.",
            eigenHere.code.c_str(), here[0], here[1], here[2],
            seq.intrinsic ? "" : " (angles in the intrinsic twin's order)", given[0], given[1],
            given[2], there[0], there[1], there[2]);
  }

  // Hamilton against JPL, scalar first against scalar last.
  const QuaternionConventions q = quaternionConventions(m.product, 4);
  const Eigen::Vector4d& h = q.hamiltonScalarLast;
  // JPL's matrix of the Hamilton numbers is the Hamilton matrix of their conjugate.
  const EulerParams readAsJpl = EulerParams::fromVector(q.jpl);
  const EulerParams firstReadAsLast = EulerParams::fromVector(q.hamiltonScalarFirst);
  wrapped(kAnswer,
          "Hamilton (x, y, z, w) = (%.4f, %.4f, %.4f, %.4f). JPL's product runs the other way, "
          "so it writes the same R with the conjugate (%.4f, %.4f, %.4f, %.4f); the Hamilton "
          "numbers read as JPL give Rᵀ, %.1f° away.",
          h[0], h[1], h[2], h[3], q.jpl[0], q.jpl[1], q.jpl[2], q.jpl[3],
          degreesBetween(m.R, readAsJpl.toActive()));
  wrapped(kAnswer,
          "Scalar first, (w, x, y, z) = (%.4f, %.4f, %.4f, %.4f), as Eigen's constructor and "
          "Blender take it. Read as scalar last it is still a unit quaternion, so nothing "
          "complains: it is a rotation %.1f° away.",
          q.hamiltonScalarFirst[0], q.hamiltonScalarFirst[1], q.hamiltonScalarFirst[2],
          q.hamiltonScalarFirst[3], degreesBetween(m.R, firstReadAsLast.toActive()));
}

}  // namespace

std::vector<LessonStep> GimbalLab::lessonSteps() {
  const auto pairSliders = [this](AppState& s) {
    bool moved = pairSlider("α and γ together", s.section<GimbalState>(), togetherDeg_, 1.0);
    moved |= pairSlider("α up, γ down (opposite)", s.section<GimbalState>(), oppositeDeg_, -1.0);
    return moved;
  };
  const auto lockAt = [this](double beta) {
    return [this, beta](AppState& s) {
      gimbalAt(s, "ZYX", 40.0, beta, 15.0);
      togetherDeg_ = 0.0;
      oppositeDeg_ = 0.0;
    };
  };
  const auto lock = [](const AppState& s, const LabView& v) {
    lockAnswer(s.section<GimbalState>(), GimbalView::of(v));
  };
  return {
      {"Euler angles", "β = 90°",
       "The middle gimbal stands at β = 90°. Move α and γ together, then opposite ways, with the "
       "sliders below. Which of the two turns the aircraft? What is still determined?",
       lockAt(90.0), pairSliders, lock, kDetermined},
      {"Euler angles", "The singular matrix",
       "Look at R in the panel. Which entries depend on β alone, and which on α and γ?",
       lockAt(90.0), nullptr,
       [](const AppState&, const LabView& v) { matrixAnswer(GimbalView::of(v)); },
       kLockLegend | kDetermined},
      {"Euler angles", "β = −90°",
       "Now β = −90°. Move α and γ together, then opposite ways. Which one leaves the body still "
       "now, and what is determined?",
       lockAt(-90.0), pairSliders, lock, kDetermined},
      {"Euler parameters", "The worked example",
       "The slide's matrix R = [1 0 0; 0 0.5 −0.87; 0 0.87 0.5] is a 60° turn about x. What "
       "are ε1..ε4, and which branch of the robust extraction computes them?",
       [](AppState& s) { gimbalAt(s, "ZXZ", 0.0, 60.0, 0.0); }, nullptr,
       [](const AppState&, const LabView& v) { workedExampleAnswer(GimbalView::of(v)); },
       kEulerParams},
      // Half a turn about body x, as Z-Y-X (0°, 0°, 180°): there β = 0, far from the
      // Tait–Bryan lock, so no lock banner stands over a quaternion lesson.
      {"Euler parameters", "Half a turn",
       "The aircraft has turned half a turn about its x axis: axis (1, 0, 0), angle 180°, so "
       "ε4 = cos 90° = 0. What does the trace formula ε1 = (r32 − r23)/(4ε4) give now, and "
       "which branch does the robust form take?",
       [](AppState& s) { gimbalAt(s, "ZYX", 0.0, 0.0, 180.0); },
       [](AppState& s) {
         const EulerParams::AxisAngle turn =
             modelOf(s.section<GimbalState>()).product.toAxisAngle();
         ImGui::Text("as an axis and angle: axis (%.3f, %.3f, %.3f), %.1f°",
                     printable(turn.axis.x(), 3), printable(turn.axis.y(), 3),
                     printable(turn.axis.z(), 3), rad2deg(turn.angle));
         return false;
       },
       [](const AppState&, const LabView& v) { halfTurnAnswer(GimbalView::of(v)); }, kEulerParams},
      {"Conventions", "The traps between tools",
       "The same R can be typed into scipy, Eigen, MATLAB or three.js. What changes with the "
       "case of 'ZYX', with Eigen's eulerAngles, and with the order and sign of a "
       "quaternion's four numbers? (Revealed, the panel's \"in other tools\" writes them.)",
       lockAt(90.0), nullptr,
       [](const AppState&, const LabView& v) { trapsAnswer(GimbalView::of(v)); },
       kConventions | kDetermined | kEulerParams},
  };
}

}  // namespace gimbal::labs::gimbal_lab
