// The gimbal lab's lesson vocabulary: its readouts (the step-through's turns, the lock and
// what it determines, R and its singular entries, the Euler parameters and the robust extraction's
// branch, the traps between tools of docs/conventions.md) and the lock lessons'
// "together"/"opposite" sliders. The steps themselves are assets/lessons/02-euler-angles.toml to
// 04-conventions.toml.
#include <cmath>
#include <cstdio>
#include <string>

#include "core/conventions.hpp"
#include "core/matrix.hpp"
#include "core/turns.hpp"
#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gimbal/gimbal_model.hpp"
#include "labs/gimbal/gimbal_panel.hpp"
#include "labs/gimbal/gimbal_state.hpp"

namespace gimbal::labs::gimbal_lab {

namespace {

using namespace gimbal::ui;

// A slider that moves α by its value and γ by `gammaSign` times it ("together": +1,
// "opposite": −1), from where the step began; returns whether it moved them.
bool pairSlider(const char* label, GimbalState& s, double& last, double gammaSign) {
  double value = last;
  const double min = -90.0, max = 90.0;
  if (!ImGui::SliderScalar(ui::placeSlider(label, 260 * uiUnit()).label.c_str(),
                           ImGuiDataType_Double, &value, &min, &max, "%+.1f°")) {
    return false;
  }
  s.alphaDeg += value - last;
  s.gammaDeg += gammaSign * (value - last);
  last = value;
  return true;
}

// The slide's rounded matrix of the worked example (docs/math.md §3).
Eigen::Matrix3d slideMatrix() {
  Eigen::Matrix3d slide;
  slide << 1, 0, 0, 0, 0.5, -0.87, 0, 0.87, 0.5;
  return slide;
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

// The triple of `seq` (radians) that Eigen's eulerAngles returns for it, in the order Eigen's
// axes are given (the intrinsic twin's), degrees; empty when no Eigen expression exists.
Eigen::MatrixXd eigenReturns(const EulerSequence& seq, const Eigen::Vector3d& angles) {
  const ToolExpression eigen =
      eigenEulerAnglesOf(eulerEquivalents(seq, angles, eulerToMatrix(seq, angles)));
  if (!eigen.returns) return {};
  return Eigen::Vector3d(rad2deg(1.0) * *eigen.returns);
}

// A triple with a negative first angle, β kept off the lock: Eigen, which keeps its first
// angle in [0°, 180°], always returns another one for it.
Eigen::Vector3d negativeFirst(const GimbalModel& m) {
  return {-std::abs(m.angles[0]) - deg2rad(10), m.angles[1] / 3 + deg2rad(20), m.angles[2]};
}

EulerSequence twinOf(const EulerSequence& seq) {
  return seq.intrinsic ? EulerSequence{{seq.axes[2], seq.axes[1], seq.axes[0]}, false}
                       : seq.toIntrinsic();
}

// Each entry of R named "r11, r13, ..." where the lock fixes it (fixed) or not.
std::string entriesWhere(const GimbalModel& m, bool fixed) {
  if (!m.locked()) return "";
  std::string list;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (m.fixedByLock(r, c) != fixed) continue;
      list += (list.empty() ? "r" : ", r") + std::to_string(r + 1) + std::to_string(c + 1);
    }
  }
  return list;
}

// How much R changes when α and γ move by 30° each, the same way or opposite ways.
double changeOfR(const GimbalState& s, double gammaSign) {
  const GimbalModel m = modelOf(s);
  return (matrixWithOffsets(s.sequence, anglesDeg(s), 30.0, gammaSign * 30.0) - m.R)
      .cwiseAbs()
      .maxCoeff();
}

Eigen::MatrixXd vector4(const Eigen::Vector4d& v) { return Eigen::MatrixXd(v); }

}  // namespace

std::vector<Readout> GimbalLab::readouts() const {
  using M = const GimbalModel&;
  // A readout of the model of the state's gimbal section.
  const auto of = [](const char* name, const char* unit, const char* meaning, Readouts drawnAs,
                     std::function<ReadoutValue(M)> f) {
    return Readout{name, unit, meaning, drawnAs,
                   [f](const AppState& s) { return f(modelOf(s.section<GimbalState>())); }};
  };
  const auto lockOnly = [](M m, double value) { return m.locked() ? value : kUndefined; };
  const auto slide = [] { return fromActiveRobust(nearestRotation(slideMatrix())); };
  const auto conventions = [](M m) { return quaternionConventions(m.product, 4); };
  return {
      of("sequence", "", "the Euler sequence, as scipy writes it", 0,
         [](M m) { return m.sequence.name(); }),
      of("angles", "°", "(α, β, γ) in the order written", 0,
         [](M m) { return Eigen::MatrixXd(Eigen::Vector3d(rad2deg(1.0) * m.angles)); }),
      of("angles_reversed", "°", "(γ, β, α): the angles of the twin sequence", 0,
         [](M m) { return Eigen::MatrixXd(Eigen::Vector3d(rad2deg(1.0) * m.angles.reverse())); }),
      of("intrinsic", "", "1 for an intrinsic sequence (capitals), 0 for extrinsic", 0,
         [](M m) { return m.sequence.intrinsic ? 1.0 : 0.0; }),
      of("rotation_matrix", "", "R, the active rotation matrix, as the panel shows it", 0,
         [](M m) { return Eigen::MatrixXd(m.shown); }),
      of("locked", "", "1 at the lock (β = ±90°, or 0°/180° for proper Euler), else 0", 0,
         [](M m) { return m.locked() ? 1.0 : 0.0; }),
      of("lock_distance", "°", "how far β is from the lock", 0,
         [](M m) { return m.lockDistanceDeg; }),
      of("determined", "", "at the lock, the one combination still determined: α−γ or α+γ",
         kDetermined,
         [](M m) { return m.locked() ? combinationSymbol(m.solution.combination) : ""; }),
      of("determined_value", "°", "that combination's value (undefined off the lock)", kDetermined,
         [lockOnly](M m) { return lockOnly(m, rad2deg(m.solution.combinationValue)); }),
      of("determines_difference", "", "at the lock, 1 when α−γ is determined, 0 for α+γ",
         kDetermined,
         [lockOnly](M m) {
           return lockOnly(m, m.solution.combination == LockCombination::AlphaMinusGamma);
         }),
      of("solved_angles", "°", "the angles the extraction returns at the lock (one choice)", 0,
         [](M m) { return Eigen::MatrixXd(Eigen::Vector3d(rad2deg(1.0) * m.solution.angles)); }),
      {"together_change", "", "max |ΔR| when α and γ both move by +30°", 0,
       [](const AppState& s) { return changeOfR(s.section<GimbalState>(), 1.0); }},
      {"opposite_change", "", "max |ΔR| when α moves by +30° and γ by −30°", 0,
       [](const AppState& s) { return changeOfR(s.section<GimbalState>(), -1.0); }},
      of("fixed_entries", "", "at the lock, the entries of R that depend on β alone", kLockLegend,
         [](M m) { return entriesWhere(m, true); }),
      of("carrier_entries", "", "at the lock, the entries that carry the determined combination",
         kLockLegend, [](M m) { return entriesWhere(m, false); }),
      of("axes_det", "", "det[a1 a2 a3] of the gimbal axes: −cos β for Z-Y-X, 0 at the lock", 0,
         [](M m) { return m.axes.det; }),
      of("eps", "", "(ε1, ε2, ε3, ε4) by the robust extraction", kEulerParams,
         [](M m) { return vector4(m.extraction.params.toVector()); }),
      of("eps_candidates", "", "the robust extraction's candidates 4εi² from R's diagonal",
         kEulerParams, [](M m) { return vector4(m.extraction.candidates); }),
      of("eps_branch", "", "the branch it takes: i of the largest candidate", kEulerParams,
         [](M m) { return 1.0 + static_cast<int>(m.extraction.branch); }),
      of("eps_divisor", "", "what that branch divides by, 4|εi|", kEulerParams,
         [](M m) {
           return 4.0 *
                  std::abs(m.extraction.params.toVector()[static_cast<int>(m.extraction.branch)]);
         }),
      of("trace_one_plus", "", "1 + r11 + r22 + r33, which the trace formula's ε4 needs",
         kEulerParams, [](M m) { return 1.0 + m.R.trace(); }),
      of("trace_eps4", "", "ε4 = ½√(1 + trace R): the trace formula's divisor / 4", kEulerParams,
         [](M m) { return 0.5 * std::sqrt(std::max(0.0, 1.0 + m.R.trace())); }),
      of("trace_eps", "", "ε by the trace formula, which divides by 4ε4", kEulerParams,
         [](M m) { return vector4(fromActiveTrace(m.R).toVector()); }),
      {"slide_error", "", "how far the slide's rounded matrix is from orthonormal, max |RᵀR − 1|",
       0, [](const AppState&) { return orthonormalityError(slideMatrix()); }},
      {"slide_eps", "", "ε of the slide's matrix, made the nearest rotation first", 0,
       [slide](const AppState&) { return vector4(slide().params.toVector()); }},
      {"slide_candidates", "", "the candidates 4εi² for the slide's nearest rotation", 0,
       [slide](const AppState&) { return vector4(slide().candidates); }},
      {"slide_branch", "", "the branch the robust extraction takes for it", 0,
       [slide](const AppState&) { return 1.0 + static_cast<int>(slide().branch); }},
      {"slide_divisor", "", "what that branch divides by, 4|εi|", 0,
       [slide](const AppState&) {
         const RobustExtraction r = slide();
         return 4.0 * std::abs(r.params.toVector()[static_cast<int>(r.branch)]);
       }},
      {"turns_made", "", "the step-through: how many of the three turns are made (3: all)", 0,
       [](const AppState& s) { return s.section<GimbalState>().turns; }},
      {"partial_matrix", "", "R after the turns made (the later angles still 0)", 0,
       [](const AppState& s) {
         const GimbalState& g = s.section<GimbalState>();
         return Eigen::MatrixXd(
             SequenceTurns::of(g.sequence, deg2rad(1.0) * anglesDeg(g)).at(g.turns));
       }},
      of("third_axis", "", "turn 3's axis in the world as it is made: x″ for Z-Y-X, z for x-y-z", 0,
         [](M m) { return Eigen::MatrixXd(SequenceTurns::of(m.sequence, m.angles).axis[2]); }),
      of("third_on_first", "°",
         "the angle between turn 3's axis and turn 1's as it then stands: 0 at the lock", kTurnLock,
         [](M m) { return rad2deg(SequenceTurns::of(m.sequence, m.angles).thirdFromFirst()); }),
      of("turn_axis", "", "the rotation's axis (Euler's theorem)", 0,
         [](M m) { return Eigen::MatrixXd(m.product.toAxisAngle().axis); }),
      of("turn_angle", "°", "the rotation's angle about that axis", 0,
         [](M m) { return rad2deg(m.product.toAxisAngle().angle); }),
      {"cos_90", "", "cos 90° in floating point", 0,
       [](const AppState&) { return std::cos(kPi / 2); }},
      of("twin", "", "the other sequence that gives this R with the angles reversed", 0,
         [](M m) { return twinOf(m.sequence).name(); }),
      of("case_flipped", "", "the sequence with only the case of its letters changed", 0,
         [](M m) {
           return EulerSequence{m.sequence.axes, !m.sequence.intrinsic}.name();
         }),
      of("case_flipped_distance", "°",
         "how far the case-flipped sequence's rotation, same angles, is from R", kConventions,
         [](M m) {
           const EulerSequence flipped{m.sequence.axes, !m.sequence.intrinsic};
           return degreesBetween(m.R, eulerToMatrix(flipped, m.angles));
         }),
      of("eigen_code", "", "Eigen's call for this sequence (empty where it has none)", kConventions,
         [](M m) { return eigenEulerAnglesOf(eulerEquivalents(m.sequence, m.angles, m.R)).code; }),
      of("eigen_angles", "°", "what Eigen's eulerAngles returns for R, in its axes' order",
         kConventions, [](M m) { return eigenReturns(m.sequence, m.angles); }),
      of("negative_first", "°", "a triple with a negative first angle, in Eigen's axes' order", 0,
         [](M m) {
           const Eigen::Vector3d n = rad2deg(1.0) * negativeFirst(m);
           return Eigen::MatrixXd(m.sequence.intrinsic ? n : Eigen::Vector3d(n.reverse()));
         }),
      of("negative_first_returns", "°", "what Eigen returns for that triple's R", kConventions,
         [](M m) { return eigenReturns(m.sequence, negativeFirst(m)); }),
      of("hamilton_xyzw", "", "the Hamilton quaternion, scalar last", kConventions,
         [conventions](M m) { return vector4(conventions(m).hamiltonScalarLast); }),
      of("hamilton_wxyz", "", "the Hamilton quaternion, scalar first", kConventions,
         [conventions](M m) { return vector4(conventions(m).hamiltonScalarFirst); }),
      of("jpl_xyzw", "", "the JPL quaternion of the same R (the conjugate)", kConventions,
         [conventions](M m) { return vector4(conventions(m).jpl); }),
      of("hamilton_read_as_jpl", "°", "how far the Hamilton numbers read as JPL are from R",
         kConventions,
         [conventions](M m) {
           return degreesBetween(m.R, EulerParams::fromVector(conventions(m).jpl).toActive());
         }),
      of("scalar_first_read_last", "°",
         "how far the scalar-first numbers read as scalar last are from R", kConventions,
         [conventions](M m) {
           return degreesBetween(
               m.R, EulerParams::fromVector(conventions(m).hamiltonScalarFirst).toActive());
         }),
  };
}

std::vector<LessonActivity> GimbalLab::lessonActivities() {
  return {
      {"pair-sliders", "sliders that move α and γ together, and opposite ways",
       [this](AppState&) {
         togetherDeg_ = 0.0;
         oppositeDeg_ = 0.0;
       },
       [this](AppState& s) {
         bool moved = pairSlider("α and γ together", s.section<GimbalState>(), togetherDeg_, 1.0);
         moved |=
             pairSlider("α up, γ down (opposite)", s.section<GimbalState>(), oppositeDeg_, -1.0);
         return moved;
       }},
  };
}

}  // namespace gimbal::labs::gimbal_lab
