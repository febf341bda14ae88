// `gimbal-lab convert`: reads one rotation in one representation and prints it in others.
// Every number comes from core/; this file only parses, checks and formats.
#include "cli/convert.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/errors.hpp"
#include "cli/numbers.hpp"
#include "cli/output.hpp"
#include "core/conventions.hpp"
#include "core/euler.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"
#include "core/turns.hpp"
#include "rotation_input/rotation_input.hpp"
#include "text/printable.hpp"

namespace gimbal::cli {
namespace {

enum class Kind { Matrix, Euler, Quaternion, AxisAngle, Equivalents, Steps };

struct KindSpec {
  Kind kind;
  EulerSequence sequence;      // for Kind::Euler, Kind::Steps, and Kind::Equivalents of one
  bool allSequences = false;   // Kind::Equivalents of all 24
  bool inputSequence = false;  // Kind::Steps of --from euler:SEQ's own angles ("steps")
};

EulerSequence parseSequence(const std::string& name) {
  try {
    return rotation_input::parseSequence(name);
  } catch (const rotation_input::InputError& e) {
    throw UsageError(e.what());
  }
}

KindSpec parseKind(const std::string& text) {
  if (text == "matrix") return {Kind::Matrix, {}};
  if (text == "quaternion") return {Kind::Quaternion, {}};
  if (text == "axis-angle") return {Kind::AxisAngle, {}};
  if (text.rfind("euler:", 0) == 0) return {Kind::Euler, parseSequence(text.substr(6))};
  if (text == "equivalents") return {Kind::Equivalents, {}, true};
  if (text == "steps") return {Kind::Steps, {}, false, true};
  if (text.rfind("steps:", 0) == 0) return {Kind::Steps, parseSequence(text.substr(6))};
  if (text.rfind("equivalents:", 0) == 0) {
    return {Kind::Equivalents, parseSequence(text.substr(12))};
  }
  throw UsageError("unknown kind " + quoteValue(text) +
                   "; valid: matrix, euler:SEQ, quaternion, axis-angle, equivalents[:SEQ], " +
                   "steps[:SEQ]" + " (SEQ one of: " + EulerSequence::allNamesText() + ")");
}

std::size_t numberCount(Kind kind) {
  switch (kind) {
    case Kind::Matrix:
      return 9;
    case Kind::Euler:
      return 3;
    case Kind::Quaternion:
    case Kind::AxisAngle:
      return 4;
    case Kind::Equivalents:
    case Kind::Steps:
      break;  // never an input
  }
  return 0;
}

struct ConvertOptions {
  std::string from;
  std::string to;
  std::vector<std::string> numbers;
  bool radians = false;
  bool passive = false;
  bool scalarFirst = false;
  bool json = false;
  bool orthonormalize = false;
  bool normalize = false;
};

// An angle as typed, in radians (degrees reduced modulo 360 first: rotation_input.hpp).
double toRadians(double angle, const ConvertOptions& opt) {
  return opt.radians ? angle : rotation_input::degreesToRadians(angle);
}

template <class T>
T repaired(const rotation_input::Repaired<T>& input) {
  if (input.warning) std::cerr << "warning: " << *input.warning << '\n';
  return input.value;
}

// The input, checked and repaired, as the active matrix R. Norms and the determinant's sign
// are taken scaled, so any finite nonzero input, 1e-300 or 1e300, gives its rotation.
Eigen::Matrix3d readRotation(const KindSpec& from, const std::vector<double>& v,
                             const ConvertOptions& opt) {
  using namespace rotation_input;
  try {
    switch (from.kind) {
      case Kind::Matrix: {
        Eigen::Matrix3d m;
        m << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
        const Eigen::Matrix3d R = repaired(readMatrix(
            m, {opt.orthonormalize, "; pass --orthonormalize to use the nearest rotation"}));
        return opt.passive ? Eigen::Matrix3d(R.transpose()) : R;
      }
      case Kind::Euler:
        return eulerToMatrix(
            from.sequence,
            Eigen::Vector3d(toRadians(v[0], opt), toRadians(v[1], opt), toRadians(v[2], opt)));
      case Kind::Quaternion: {
        const Eigen::Vector4d e = opt.scalarFirst ? Eigen::Vector4d(v[1], v[2], v[3], v[0])
                                                  : Eigen::Vector4d(v[0], v[1], v[2], v[3]);
        return repaired(readQuaternion(
                            e, {opt.normalize, "; pass --normalize to scale it to unit length"}))
            .toActive();
      }
      case Kind::AxisAngle:
        return readAxisAngle(Eigen::Vector3d(v[0], v[1], v[2]), toRadians(v[3], opt)).toActive();
      case Kind::Equivalents:
      case Kind::Steps:
        break;  // refused as an input by runConvert
    }
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return Eigen::Matrix3d::Identity();
}

// --- output -------------------------------------------------------------------------

struct Output {
  std::ostringstream text;
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  nlohmann::ordered_json eulers = nlohmann::ordered_json::array();
  nlohmann::ordered_json equivalents = nlohmann::ordered_json::array();  // one per sequence
};

std::string angleUnit(const ConvertOptions& opt) { return opt.radians ? " rad" : "°"; }

void addMatrix(Output& out, const Eigen::Matrix3d& R, const ConvertOptions& opt) {
  const Eigen::Matrix3d M = opt.passive ? Eigen::Matrix3d(R.transpose()) : R;
  out.text << (opt.passive ? "matrix C (passive, v_body = C v_world, C = R^T)\n"
                           : "matrix R (active, v_world = R v_body)\n");
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) {
    out.text << "  " << formatRow({M(i, 0), M(i, 1), M(i, 2)}) << '\n';
    rows.push_back({M(i, 0), M(i, 1), M(i, 2)});
  }
  out.json["matrix"] = rows;
}

void addQuaternion(Output& out, const Eigen::Matrix3d& R) {
  const RobustExtraction ex = fromActiveRobust(R);
  const Eigen::Vector4d e = ex.params.toVector();
  out.text << "quaternion (Euler parameters, scalar last: ε1 ε2 ε3 ε4)\n"
           << "  " << formatRow({e[0], e[1], e[2], e[3]}) << '\n'
           << "  robust extraction: branch " << toString(ex.branch)
           << ", the largest of the candidates 4ε1², 4ε2², 4ε3², 4ε4²\n"
           << "  "
           << formatRow({ex.candidates[0], ex.candidates[1], ex.candidates[2], ex.candidates[3]})
           << '\n';
  out.json["quaternion"] = {e[0], e[1], e[2], e[3]};
}

// Euler's theorem, checked on the numbers: the axis is R's eigenvector of eigenvalue 1
// (|R·a − a| at rounding level) and trace R = 1 + 2 cos φ.
void addAxisAngle(Output& out, const Eigen::Matrix3d& R, const ConvertOptions& opt) {
  const EulerParams::AxisAngle aa = fromActiveRobust(R).params.toAxisAngle();
  const double angle = opt.radians ? aa.angle : rad2deg(aa.angle);
  const double residual = (R * aa.axis - aa.axis).norm();
  const double trace = R.trace();
  out.text << "axis-angle\n"
           << "  axis  " << formatRow({aa.axis[0], aa.axis[1], aa.axis[2]}) << '\n'
           << "  angle " << formatNumber(angle) << angleUnit(opt) << '\n'
           << "  Euler's theorem: |R·a − a| = " << formatNumber(residual)
           << ", trace R = " << formatNumber(trace)
           << " = 1 + 2 cos φ = " << formatNumber(1 + 2 * std::cos(aa.angle)) << '\n';
  out.json["axis_angle"] = {{"axis", {aa.axis[0], aa.axis[1], aa.axis[2]}},
                            {"angle", angle},
                            {"eigen_residual", residual},
                            {"trace", trace}};
}

std::string describe(const EulerSequence& seq) {
  static const char* const kAxisNames[] = {"x", "y", "z"};
  static const char* const kAngles[] = {"α", "β", "γ"};
  // Extrinsic "xyz" (α, β, γ) is intrinsic "ZYX" with the angles reversed: Rz(γ)·Ry(β)·Rx(α).
  const EulerSequence in = seq.toIntrinsic();
  std::string product = "R =";
  for (int i = 0; i < 3; ++i) {
    product += std::string(i ? "·R" : " R") + kAxisNames[in.axes[i]] + "(" +
               kAngles[seq.intrinsic ? i : 2 - i] + ")";
  }
  return std::string(seq.intrinsic ? "intrinsic, about the moving axes: "
                                   : "extrinsic, about the fixed axes: ") +
         product;
}

void addEuler(Output& out, const EulerSequence& seq, const Eigen::Matrix3d& R,
              const ConvertOptions& opt) {
  const EulerSolution sol = matrixToEuler(seq, R);
  const double unit = opt.radians ? 1.0 : rad2deg(1.0);
  const Eigen::Vector3d a = sol.angles * unit;
  out.text << "euler " << seq.name() << " (" << describe(seq) << ")\n"
           << "  α β γ " << formatRow({a[0], a[1], a[2]}) << angleUnit(opt) << '\n';
  nlohmann::ordered_json determined = nullptr;
  nlohmann::ordered_json second = nullptr;  // none at lock: a whole family instead
  if (sol.gimbalLock) {
    const std::string combo = sol.combination == LockCombination::AlphaMinusGamma ? "α−γ" : "α+γ";
    const double value = sol.combinationValue * unit;
    out.text << "  GIMBAL LOCK: only " << combo << " = " << formatNumber(value) << angleUnit(opt)
             << " is determined; shown with γ = 0\n";
    determined = {{"combination", toString(sol.combination)}, {"value", value}};
  } else if (sol.second) {
    const Eigen::Vector3d b = *sol.second * unit;
    out.text << "  or    " << formatRow({b[0], b[1], b[2]}) << angleUnit(opt)
             << "  (the second solution)\n";
    second = {b[0], b[1], b[2]};
  }
  out.text << "  distance to lock " << formatNumber(rad2deg(sol.distanceToLock)) << "°\n";
  out.eulers.push_back({{"seq", seq.name()},
                        {"angles", {a[0], a[1], a[2]}},
                        {"second", second},
                        {"gimbal_lock", sol.gimbalLock},
                        {"determined", determined}});
}

// The rotation turn by turn (core/turns.hpp): the matrix and the quaternion after each of
// the three turns, each turn's axis, and at lock turn 3's axis on turn 1's.
void addSteps(Output& out, const EulerSequence& seq, const Eigen::Vector3d& angles,
              const ConvertOptions& opt) {
  static const char* const kAngles[] = {"α", "β", "γ"};
  const SequenceTurns t = SequenceTurns::of(seq, angles);
  const double unit = opt.radians ? 1.0 : rad2deg(1.0);
  const Eigen::Vector3d a = angles * unit;
  out.text << "steps " << seq.name() << " (" << describe(seq) << "), α β γ "
           << formatRow({a[0], a[1], a[2]}) << angleUnit(opt) << '\n';
  nlohmann::ordered_json turns = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i + 1);
    const Eigen::Matrix3d& M = t.after[k];
    const Eigen::Vector4d q = t.productAfter[k].toVector();
    const Eigen::Vector3d& axis = t.axis[static_cast<std::size_t>(i)];
    out.text << "  turn " << i + 1 << ": " << kAngles[i] << " about " << t.axisName(i) << " = "
             << formatRow({axis[0], axis[1], axis[2]}) << '\n';
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (int r = 0; r < 3; ++r) {
      out.text << "    " << (r ? "     " : "R" + std::to_string(i + 1) + " = ")
               << formatRow({M(r, 0), M(r, 1), M(r, 2)}) << '\n';
      rows.push_back({M(r, 0), M(r, 1), M(r, 2)});
    }
    out.text << "    q" << i + 1 << " = " << formatRow({q[0], q[1], q[2], q[3]}) << '\n';
    turns.push_back({{"about", t.axisName(i)},
                     {"axis", {axis[0], axis[1], axis[2]}},
                     {"matrix", rows},
                     {"quaternion", {q[0], q[1], q[2], q[3]}}});
  }
  const double apart = rad2deg(t.thirdFromFirst());
  out.text << "  turn 3's axis is " << formatNumber(apart) << "° from turn 1's as it then stands"
           << (matrixToEuler(seq, t.after[3]).gimbalLock ? ": gimbal lock, turns 1 and 3 act as one"
                                                         : "")
           << '\n';
  out.json["steps"] = {{"seq", seq.name()},
                       {"angles", {a[0], a[1], a[2]}},
                       {"turns", turns},
                       {"third_from_first", apart}};
}

// Each tool's expression, or "cannot" with the reason, as text and as {"code", "note"} (and
// "returns" for Eigen's eulerAngles), keyed by tool.
nlohmann::ordered_json addTools(std::ostringstream& text,
                                const std::vector<ToolExpression>& tools) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const ToolExpression& t : tools) {
    char label[24];
    std::snprintf(label, sizeof label, "    %-19s", t.tool.c_str());
    text << label << (t.expressible() ? t.code : "cannot") << '\n'
         << "                       " << t.note << '\n';
    nlohmann::ordered_json entry = {{"code", t.expressible() ? nlohmann::ordered_json(t.code)
                                                             : nlohmann::ordered_json(nullptr)},
                                    {"note", t.note}};
    if (t.returns) entry["returns"] = {(*t.returns)[0], (*t.returns)[1], (*t.returns)[2]};
    json[t.tool] = entry;
  }
  return json;
}

// The Rosetta stone (core/conventions.hpp) for one sequence, at the angles "euler" gives.
void addEquivalents(Output& out, const EulerSequence& seq, const Eigen::Matrix3d& R,
                    const ConvertOptions& opt) {
  const Eigen::Vector3d angles = matrixToEuler(seq, R).angles;
  const Eigen::Vector3d a = angles * (opt.radians ? 1.0 : rad2deg(1.0));
  out.text << "  euler " << seq.name() << ", α β γ " << formatRow({a[0], a[1], a[2]})
           << angleUnit(opt) << '\n';
  nlohmann::ordered_json tools = addTools(out.text, eulerEquivalents(seq, angles, R));
  out.equivalents.push_back(
      {{"seq", seq.name()}, {"angles", {a[0], a[1], a[2]}}, {"tools", tools}});
}

// The quaternion in the three conventions and in each tool: printed once, before the first
// sequence's equivalents.
nlohmann::ordered_json addQuaternionConventions(std::ostringstream& text,
                                                const Eigen::Matrix3d& R) {
  const QuaternionConventions q = quaternionConventions(fromActive(R));
  const auto row = [](const Eigen::Vector4d& v) { return formatRow({v[0], v[1], v[2], v[3]}); };
  text << "equivalents: the active R in other tools (docs/conventions.md)\n"
       << "  quaternion\n"
       << "    Hamilton, scalar last  ε1 ε2 ε3 ε4 " << row(q.hamiltonScalarLast) << '\n'
       << "    Hamilton, scalar first ε4 ε1 ε2 ε3 " << row(q.hamiltonScalarFirst) << '\n'
       << "    JPL (conjugate)        ε1 ε2 ε3 ε4 " << row(q.jpl) << '\n';
  const auto list = [](const Eigen::Vector4d& v) {
    return nlohmann::ordered_json{v[0], v[1], v[2], v[3]};
  };
  return {{"hamilton_scalar_last", list(q.hamiltonScalarLast)},
          {"hamilton_scalar_first", list(q.hamiltonScalarFirst)},
          {"jpl", list(q.jpl)},
          {"tools", addTools(text, q.tools)}};
}

std::vector<KindSpec> parseTargets(const std::string& list) {
  std::vector<KindSpec> targets;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    if (item == "all") {
      for (const char* k : {"matrix", "quaternion", "axis-angle"}) targets.push_back(parseKind(k));
      for (const auto& name : EulerSequence::allNames()) {
        targets.push_back(parseKind("euler:" + name));
      }
      targets.push_back(parseKind("equivalents"));
    } else {
      targets.push_back(parseKind(item));
    }
  }
  if (targets.empty()) throw UsageError("--to needs at least one kind");
  return targets;
}

void runConvert(const ConvertOptions& opt) {
  const KindSpec from = parseKind(opt.from);
  if (from.kind == Kind::Equivalents)
    throw UsageError("equivalents is an output kind, not an input");
  const std::vector<KindSpec> targets = parseTargets(opt.to);
  for (const KindSpec& target : targets) {
    if (target.inputSequence && from.kind != Kind::Euler) {
      throw UsageError("steps needs --from euler:SEQ (or name the sequence: steps:SEQ)");
    }
  }
  const std::size_t expected = numberCount(from.kind);
  if (opt.numbers.size() != expected) {
    throw UsageError("--from " + quoteValue(opt.from) + " takes " + std::to_string(expected) +
                     " numbers, got " + std::to_string(opt.numbers.size()));
  }
  std::vector<double> values;
  for (const auto& text : opt.numbers) values.push_back(parseFiniteNumber(text));

  const Eigen::Matrix3d R = readRotation(from, values, opt);
  // The angles a step-through of the input's own sequence turns by: as typed.
  const Eigen::Vector3d typed =
      from.kind == Kind::Euler
          ? Eigen::Vector3d(toRadians(values[0], opt), toRadians(values[1], opt),
                            toRadians(values[2], opt))
          : Eigen::Vector3d::Zero();
  Output out;
  nlohmann::ordered_json quaternionConventionsJson;
  for (const KindSpec& target : targets) {
    switch (target.kind) {
      case Kind::Matrix:
        addMatrix(out, R, opt);
        break;
      case Kind::Quaternion:
        addQuaternion(out, R);
        break;
      case Kind::AxisAngle:
        addAxisAngle(out, R, opt);
        break;
      case Kind::Euler:
        addEuler(out, target.sequence, R, opt);
        break;
      case Kind::Steps:
        if (target.inputSequence) {
          addSteps(out, from.sequence, typed, opt);
        } else {
          addSteps(out, target.sequence, matrixToEuler(target.sequence, R).angles, opt);
        }
        break;
      case Kind::Equivalents:
        if (quaternionConventionsJson.is_null()) {
          quaternionConventionsJson = addQuaternionConventions(out.text, R);
        }
        if (target.allSequences) {
          for (const auto& name : EulerSequence::allNames()) {
            addEquivalents(out, *EulerSequence::parse(name), R, opt);
          }
        } else {
          addEquivalents(out, target.sequence, R, opt);
        }
        break;
    }
  }
  if (opt.json) {
    // One sequence asked: "euler" is that object; several: a list in the order asked.
    if (out.eulers.size() == 1) out.json["euler"] = out.eulers[0];
    if (out.eulers.size() > 1) out.json["euler"] = out.eulers;
    if (!quaternionConventionsJson.is_null()) {
      out.json["equivalents"] = {{"quaternion", quaternionConventionsJson},
                                 {"euler", out.equivalents}};
    }
    print(out.json.dump() + '\n');
  } else {
    print(out.text.str());
  }
}

}  // namespace

void addConvertCommand(CLI::App& app) {
  auto opt = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand(
      "convert", "Convert one rotation between matrix, Euler angles, quaternion and axis-angle.");
  cmd->add_option("--from", opt->from, "input KIND: matrix | euler:SEQ | quaternion | axis-angle")
      ->required();
  cmd->add_option("--to", opt->to, "output KIND[,KIND...], or 'all'")->required();
  cmd->add_flag("--radians", opt->radians, "angles in radians (default: degrees)");
  cmd->add_flag("--passive", opt->passive, "read and print matrices as C = R^T (spacecraft style)");
  cmd->add_flag("--scalar-first", opt->scalarFirst,
                "quaternions as ε4 ε1 ε2 ε3 (default: scalar last)");
  cmd->add_flag("--json", opt->json, "print one JSON object holding only the requested keys");
  cmd->add_flag("--orthonormalize", opt->orthonormalize,
                "accept a matrix of any orthonormality error and use the nearest rotation");
  cmd->add_flag("--normalize", opt->normalize, "accept a quaternion of any nonzero norm");
  cmd->add_option("numbers", opt->numbers, "the input's numbers (see KINDS)");
  cmd->footer(R"(KINDS
  matrix       9 numbers, row-major (active R unless --passive)
  euler:SEQ    3 angles; SEQ as in scipy: upper case intrinsic (ZYX = Rz·Ry·Rx about
               the moving axes), lower case extrinsic (xyz about the fixed axes).
               Tait-Bryan: XYZ XZY YXZ YZX ZXY ZYX; proper Euler: XYX XZX YXY YZY ZXZ ZYZ
  quaternion   ε1 ε2 ε3 ε4 (vector part, then scalar), or ε4 first with --scalar-first
  axis-angle   ax ay az angle
  steps[:SEQ]  (output only) the rotation turn by turn: the matrix and the quaternion after
               each of the three turns and each turn's axis; "steps" turns by the angles
               typed with --from euler:SEQ, steps:SEQ by the angles euler:SEQ gives
  equivalents  (output only) the active R in scipy, Eigen, MATLAB, three.js, Blender, ROS tf2
               and Unity, for all 24 sequences, or for one with equivalents:SEQ; and the
               quaternion scalar last, scalar first and JPL (docs/conventions.md)

Output ranges: first and third angle in (-180°, 180°]; middle in [-90°, 90°] (Tait-Bryan)
or [0°, 180°] (proper Euler). At gimbal lock only α-γ or α+γ is determined; the output
says which and gives the member of the family with γ = 0.
A matrix off orthonormal by at most 0.01, or a quaternion whose norm is off by at most 0.01,
is repaired with a warning on stderr. Bad input: one line on stderr, exit status 2.
Numbers that look like options (-.5, -inf) go after --, which ends the options.

EXAMPLES
  The seeds' worked example, a 60° turn about x typed from a slide:
    gimbal-lab convert --from matrix --to quaternion  1 0 0  0 0.5 -0.87  0 0.87 0.5
  Gimbal lock of Z-Y-X at β = 90°: only α-γ = 25° is determined:
    gimbal-lab convert --from euler:ZYX --to euler:ZYX,matrix 40 90 15
  Z-Y-X one turn at a time; at β = 90° turn 3's axis falls on turn 1's:
    gimbal-lab convert --from euler:ZYX --to steps 40 90 15
  Everything, as JSON:
    gimbal-lab convert --from axis-angle --to all --json 0 0 1 30
  Spacecraft-style passive matrix from a scalar-first quaternion:
    gimbal-lab convert --from quaternion --scalar-first --to matrix --passive 0.9659258 0 0 0.2588190)");
  // "-inf", "-.5" or "-x" look like options to CLI11; keep them so that the error says what
  // they are. After "--" every argument is a number; CLI11 leaves the "--" itself here.
  cmd->allow_extras();
  cmd->callback([opt, cmd] {
    for (const std::string& extra : cmd->remaining()) {
      if (extra == "--") continue;
      parseFiniteNumber(extra);  // throws "not a number" / "not a finite number"
      throw UsageError(quoteValue(extra) + " looks like an option; put the numbers after --");
    }
    runConvert(*opt);
  });
}

}  // namespace gimbal::cli
