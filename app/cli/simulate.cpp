// `gimbal-lab simulate`: every number comes from core/ (rate_comparison, attitude,
// interpolation, platform); this file only parses, checks and writes the samples.
#include "cli/simulate.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/errors.hpp"
#include "cli/numbers.hpp"
#include "core/attitude.hpp"
#include "core/euler.hpp"
#include "core/interpolation.hpp"
#include "core/platform.hpp"
#include "core/quaternion.hpp"
#include "core/rate_comparison.hpp"
#include "rotation_input/rotation_input.hpp"
#include "text/printable.hpp"

namespace gimbal::cli {
namespace {

// 10⁷ steps of the rate comparison take about 8 s here; more is a typo, not a lesson.
constexpr double kMaxSteps = 1e7;

// The shortest text that reads back as the same double, so that tests can compare with the
// library bit for bit.
std::string exactText(double v) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  return std::string(buffer, end);
}

std::vector<double> parseNumbers(const std::vector<std::string>& texts) {
  std::vector<double> values;
  for (const std::string& text : texts) values.push_back(parseFiniteNumber(text));
  return values;
}

Eigen::Vector3d vector3(const std::vector<std::string>& texts) {
  const std::vector<double> v = parseNumbers(texts);
  return {v[0], v[1], v[2]};
}

EulerSequence readSequence(const std::string& name) {
  try {
    return rotation_input::parseSequence(name);
  } catch (const rotation_input::InputError& e) {
    throw UsageError(e.what());
  }
}

// --- the sample stream --------------------------------------------------------------------

// One sample as CSV cells and as a JSON object at once, so that both forms hold the same
// quantities under the same names. A vector `name` becomes the CSV columns name_<suffix>,
// one per character of `suffixes`, and one JSON array.
class Row {
 public:
  void number(const std::string& name, double v) {
    columns_.push_back(name);
    cells_.push_back(exactText(v));
    json_[name] = v;
  }
  void flag(const std::string& name, bool v) {
    columns_.push_back(name);
    cells_.push_back(v ? "1" : "0");
    json_[name] = v;
  }
  // An absent vector is empty cells in CSV and null in JSON.
  template <int N>
  void vector(const std::string& name, const std::optional<Eigen::Matrix<double, N, 1>>& v,
              const char (&suffixes)[N + 1], double scale = 1.0) {
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
    for (int i = 0; i < N; ++i) {
      columns_.push_back(name + "_" + suffixes[i]);
      cells_.push_back(v ? exactText(scale * (*v)[i]) : "");
      if (v) array.push_back(scale * (*v)[i]);
    }
    json_[name] = v ? array : nlohmann::ordered_json(nullptr);
  }

  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<std::string>& cells() const { return cells_; }
  const nlohmann::ordered_json& json() const { return json_; }

 private:
  std::vector<std::string> columns_;
  std::vector<std::string> cells_;
  nlohmann::ordered_json json_ = nlohmann::ordered_json::object();
};

std::string joined(const std::vector<std::string>& items) {
  std::string line;
  for (const std::string& item : items) line += (line.empty() ? "" : ",") + item;
  return line;
}

// Writes rows as they come, so that a long run needs no memory for its samples: CSV with a
// header row, or {"samples": [...], "summary": {...}} with one sample a line.
class SampleWriter {
 public:
  explicit SampleWriter(bool json) : json_(json) {}

  void write(const Row& row) {
    if (json_) {
      std::cout << (first_ ? "{\"samples\":[\n" : ",\n") << row.json().dump();
    } else {
      if (first_) std::cout << joined(row.columns()) << '\n';
      std::cout << joined(row.cells()) << '\n';
    }
    first_ = false;
  }
  // CSV has no place for a summary; JSON puts it beside the samples.
  void finish(const nlohmann::ordered_json& summary = nullptr) {
    if (!json_) return;
    std::cout << "\n]";
    if (!summary.is_null()) std::cout << ",\"summary\":" << summary.dump();
    std::cout << "}\n";
  }

 private:
  bool json_;
  bool first_ = true;
};

// --- options shared by both commands ---------------------------------------------------------

struct RunOptions {
  std::string step;
  std::string duration;
  long every = 1;
  bool csv = false;
  bool json = false;
};

void addFormatOptions(CLI::App* cmd, bool& csv, bool& json) {
  auto* csvFlag = cmd->add_flag("--csv", csv, "CSV with a header row (the default)");
  cmd->add_flag("--json", json, "one JSON object, {\"samples\": [...]}")->excludes(csvFlag);
}

void addRunOptions(CLI::App* cmd, RunOptions& run) {
  cmd->add_option("--step", run.step, "the time step h, seconds (> 0)")->required();
  cmd->add_option("--duration", run.duration, "the time T to simulate, seconds (> 0)")->required();
  cmd->add_option("--every", run.every,
                  "print every Nth step (default 1); the last is printed too");
  addFormatOptions(cmd, run.csv, run.json);
}

struct Timing {
  double h;
  long steps;
  long every;
};

// h, T and the number of steps (the last may overshoot T by less than h), and --every, checked.
Timing readTiming(const RunOptions& run) {
  const double h = parseFiniteNumber(run.step);
  const double duration = parseFiniteNumber(run.duration);
  if (h <= 0.0) throw UsageError("--step must be > 0 seconds, got " + run.step);
  if (duration <= 0.0) throw UsageError("--duration must be > 0 seconds, got " + run.duration);
  if (run.every < 1) throw UsageError("--every must be >= 1, got " + std::to_string(run.every));
  const double steps = stepCount(h, duration);
  if (steps > kMaxSteps) {
    throw UsageError("--duration / --step is " + exactText(steps) +
                     " steps; at most 10000000 are allowed");
  }
  return {h, static_cast<long>(steps), run.every};
}

// Steps 0, N, 2N, ... and the last one.
bool isPrinted(long n, const Timing& timing) { return n % timing.every == 0 || n == timing.steps; }

// --- simulate rates ---------------------------------------------------------------------------

struct RatesOptions {
  std::vector<std::string> omega;  // P Q R
  std::vector<std::string> start;  // SEQ A B C
  bool radians = false;
  RunOptions run;
};

Row rateRow(const RateSample& s, bool radians) {
  const double unit = radians ? 1.0 : rad2deg(1.0);
  Row row;
  row.number("t", s.t);
  row.vector<4>("q_ref", s.reference.toVector(), "1234");
  row.vector<4>("q_rk4", s.rk4.toVector(), "1234");
  row.vector<3>("euler_int", s.eulerIntegrated, "abc", unit);
  row.vector<3>("euler_ref", s.referenceEuler.angles, "abc", unit);
  row.vector<3>("rate", s.referenceRates, "abc", unit);
  row.number("beta", s.beta() * unit);
  row.number("err_rk4_deg", s.errRk4Deg);
  row.number("err_euler_deg", s.errEulerDeg);
  row.flag("lock", s.referenceAtLock());
  row.flag("euler_failed", s.eulerFailedAt.has_value());
  return row;
}

void runRates(const RatesOptions& opt) {
  const double toRad = opt.radians ? 1.0 : deg2rad(1.0);
  RateComparison settings;
  settings.omega = vector3(opt.omega) * toRad;
  settings.sequence = readSequence(opt.start[0]);
  settings.startAngles =
      vector3(std::vector<std::string>(opt.start.begin() + 1, opt.start.end())) * toRad;
  const Timing timing = readTiming(opt.run);
  settings.step = timing.h;

  SampleWriter writer(opt.run.json);
  RateStepper stepper(settings);
  for (long n = 0; n <= timing.steps; ++n) {
    if (n > 0) stepper.step();
    if (isPrinted(n, timing)) writer.write(rateRow(stepper.sample(), opt.radians));
  }
  writer.finish();
}

// --- simulate control -------------------------------------------------------------------------

struct ControlOptions {
  std::vector<std::string> inertia;     // I1 I2 I3
  std::string k;                        // k
  std::vector<std::string> kd;          // D1 [D2 D3]
  std::vector<std::string> start;       // KIND NUMBERS...
  std::vector<std::string> startRates;  // P Q R, rad/s
  std::vector<std::string> desired;     // KIND NUMBERS...
  std::string law;
  RunOptions run;
};

// The numbers after an option's KIND, which must be `count` of them.
std::vector<std::string> kindNumbers(const std::string& option,
                                     const std::vector<std::string>& tokens, std::size_t count) {
  const std::vector<std::string> texts(tokens.begin() + 1, tokens.end());
  if (texts.size() != count) {
    throw UsageError(option + " " + tokens[0] + " takes " + std::to_string(count) +
                     " numbers, got " + std::to_string(texts.size()));
  }
  return texts;
}

bool isEulerKind(const std::string& kind) { return kind.rfind("euler:", 0) == 0; }

struct EulerAttitude {
  EulerSequence sequence;
  Eigen::Vector3d angles;  // radians, in the order written
};

// `euler:SEQ A B C`, degrees.
EulerAttitude readEuler(const std::string& option, const std::vector<std::string>& tokens) {
  const EulerSequence seq = readSequence(tokens[0].substr(6));
  return {seq, vector3(kindNumbers(option, tokens, 3)) * deg2rad(1.0)};
}

// `axis-angle X Y Z DEG`, `quaternion E1 E2 E3 E4` (scalar last) or `euler:SEQ A B C`.
EulerParams readAttitude(const std::string& option, const std::vector<std::string>& tokens) {
  const std::string& kind = tokens[0];
  try {
    if (kind == "axis-angle") {
      const std::vector<double> v = parseNumbers(kindNumbers(option, tokens, 4));
      return rotation_input::readAxisAngle(Eigen::Vector3d(v[0], v[1], v[2]), deg2rad(v[3]));
    }
    if (kind == "quaternion") {
      const std::vector<double> v = parseNumbers(kindNumbers(option, tokens, 4));
      // Repaired without a warning: the run's rows show the quaternion it starts from.
      return rotation_input::readQuaternion(Eigen::Vector4d(v[0], v[1], v[2], v[3]),
                                            {false, " (within 0.01 of 1 it is normalised)"})
          .value;
    }
  } catch (const rotation_input::InputError& e) {
    throw UsageError(option + ": " + e.what());
  }
  if (isEulerKind(kind)) {
    const EulerAttitude e = readEuler(option, tokens);
    return fromEuler(e.sequence, e.angles);
  }
  throw UsageError(option + ": unknown kind " + quoteValue(kind) +
                   "; valid: axis-angle X Y Z DEG, quaternion E1 E2 E3 E4, euler:SEQ A B C");
}

std::vector<double> positiveNumbers(const std::string& option,
                                    const std::vector<std::string>& texts) {
  const std::vector<double> values = parseNumbers(texts);
  for (double v : values) {
    if (v <= 0.0) {
      std::string given;
      for (const std::string& text : texts) given += " " + text;
      throw UsageError(option + ": every value must be > 0, got" + given);
    }
  }
  return values;
}

Row controlRow(const SimulationSample& s) {
  Row row;
  row.number("t", s.t);
  row.vector<4>("q", s.state.q.toVector(), "1234");
  row.vector<4>("q_e", s.qe.toVector(), "1234");
  row.vector<3>("omega", s.state.omega, "123");
  row.vector<3>("u", s.torque, "123");
  row.number("V", s.V);
  row.number("V_dot", s.Vdot);
  row.number("eta_e", s.qe.eta);
  row.number("angle_turned_deg", rad2deg(s.angleTurned));
  return row;
}

void runControl(const ControlOptions& opt) {
  RigidBody body;
  const std::vector<double> inertia = positiveNumbers("--inertia", opt.inertia);
  body.inertia = Eigen::Vector3d(inertia[0], inertia[1], inertia[2]).asDiagonal();

  AttitudeController controller;
  controller.k = parseFiniteNumber(opt.k);
  if (controller.k <= 0.0) throw UsageError("--k must be > 0, got " + opt.k);
  if (opt.kd.size() == 2) throw UsageError("--kd takes 1 number (K_d = D·1) or 3 (a diagonal)");
  const std::vector<double> kd = positiveNumbers("--kd", opt.kd);
  const Eigen::Vector3d kdDiagonal =
      kd.size() == 1 ? Eigen::Vector3d::Constant(kd[0]) : Eigen::Vector3d(kd[0], kd[1], kd[2]);
  controller.Kd = kdDiagonal.asDiagonal();
  if (opt.law != "plain" && opt.law != "sign-eta") {
    throw UsageError("unknown --law " + quoteValue(opt.law) + "; valid: plain, sign-eta");
  }
  controller.useSignEta = opt.law == "sign-eta";
  if (!opt.desired.empty()) controller.desired = readAttitude("--desired", opt.desired);

  AttitudeState start;
  start.q = readAttitude("--start", opt.start);
  if (!opt.startRates.empty()) start.omega = vector3(opt.startRates);
  const Timing timing = readTiming(opt.run);

  SampleWriter writer(opt.run.json);
  AttitudeSimulation sim(body, controller, start, timing.h);
  for (long n = 0; n <= timing.steps; ++n) {
    if (n > 0) sim.step();
    if (isPrinted(n, timing)) writer.write(controlRow(sim.sample()));
  }
  const SimulationSample& last = sim.sample();
  writer.finish({{"angle_turned_deg", rad2deg(last.angleTurned)},
                 {"final_error_deg", rad2deg(last.qe.toAxisAngle().angle)},
                 {"max_V_increase", sim.maxLyapunovIncrease()}});
}

// --- simulate interpolate ---------------------------------------------------------------------

// Samples are exact evaluations of closed forms; a million is far past any plot.
constexpr long kMaxSamples = 1000000;
// Each path's length comes from at least this many Simpson intervals over the whole path.
constexpr long kLengthIntervals = 1024;

struct InterpolateOptions {
  std::vector<std::string> from;  // euler:SEQ A B C
  std::vector<std::string> to;
  long samples = 0;
  bool longWay = false;
  bool csv = false;
  bool json = false;
};

EulerAttitude readEulerEnd(const std::string& option, const std::vector<std::string>& tokens) {
  if (!isEulerKind(tokens[0])) {
    throw UsageError(option + ": unknown kind '" + tokens[0] + "'; valid: euler:SEQ A B C");
  }
  return readEuler(option, tokens);
}

void runInterpolate(const InterpolateOptions& opt) {
  const EulerAttitude from = readEulerEnd("--from", opt.from);
  const EulerAttitude to = readEulerEnd("--to", opt.to);
  if (from.sequence.name() != to.sequence.name()) {
    throw UsageError("--from and --to must be in the same sequence (got " + from.sequence.name() +
                     " and " + to.sequence.name() + "): the Euler path mixes the angles of one");
  }
  if (opt.samples < 2 || opt.samples > kMaxSamples) {
    throw UsageError("--samples must be within [2, 1000000], got " + std::to_string(opt.samples));
  }
  const InterpolationEnds ends{from.sequence, from.angles, to.angles, !opt.longWay};
  const EulerParams b = fromEuler(ends.sequence, ends.to);
  const long segments = opt.samples - 1;
  const int intervals =
      static_cast<int>(std::max(2L, (kLengthIntervals + segments - 1) / segments));

  SampleWriter writer(opt.json);
  std::array<double, 3> length{};
  for (long i = 0; i <= segments; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(segments);
    Row row;
    row.number("s", s);
    for (Interpolation m : kInterpolations) {
      row.vector<4>("q_" + std::string(toString(m)), interpolate(m, ends, s).toVector(), "1234");
    }
    for (Interpolation m : kInterpolations) {
      const auto k = static_cast<std::size_t>(m);
      if (i > 0)
        length[k] += pathLength(m, ends, static_cast<double>(i - 1) / segments, s, intervals);
      row.number("omega_" + std::string(toString(m)) + "_deg", rad2deg(angularSpeed(m, ends, s)));
      row.number("to_go_" + std::string(toString(m)) + "_deg",
                 rad2deg(angleBetween(interpolate(m, ends, s), b)));
      row.number("length_" + std::string(toString(m)) + "_deg", rad2deg(length[k]));
    }
    writer.write(row);
  }
  const QuaternionEnds q = quaternionEnds(ends);
  nlohmann::ordered_json lengths;
  for (Interpolation m : kInterpolations) {
    lengths[std::string(toString(m))] = rad2deg(length[static_cast<std::size_t>(m)]);
  }
  writer.finish({{"shortest_deg", rad2deg(angleBetween(q.a, q.b))},
                 {"flipped", q.flipped},
                 {"length_deg", lengths}});
}

// --- simulate platform ------------------------------------------------------------------------

// The servo's explicit step stays stable and accurate below this (its gain is 10/s).
constexpr double kMaxPlatformStep = 0.1;

struct PlatformOptions {
  std::string path;
  std::vector<std::string> omega;  // P Q R, °/s, for --path rates
  std::string servoLimit = "60";   // °/s
  RunOptions run;
};

PlatformSettings platformSettings(const PlatformOptions& opt) {
  PlatformSettings settings;
  if (opt.path == "rates") {
    if (opt.omega.empty()) throw UsageError("--path rates needs --omega P Q R");
    settings = constantRates(vector3(opt.omega) * deg2rad(1.0));
  } else {
    const auto& paths = vehiclePaths();
    const auto found = std::find_if(paths.begin(), paths.end(),
                                    [&](const VehiclePath& p) { return opt.path == p.name; });
    if (found == paths.end()) {
      throw UsageError("unknown --path '" + opt.path +
                       "'; valid: pitch-over, barrel-roll, tumble, rates");
    }
    if (!opt.omega.empty()) throw UsageError("--omega goes with --path rates only");
    settings = found->settings;
  }
  const double limit = parseFiniteNumber(opt.servoLimit);
  if (limit <= 0.0) throw UsageError("--servo-limit must be > 0 °/s, got " + opt.servoLimit);
  settings.servoLimit = deg2rad(limit);
  return settings;
}

Row platformRow(const PlatformSample& s) {
  const double deg = rad2deg(1.0);
  Row row;
  row.number("t", s.t);
  row.vector<4>("q", s.q.toVector(), "1234");
  row.vector<3>("omega", s.omega, "123", deg);
  row.vector<3>("three", s.three, "abc", deg);
  row.vector<3>("three_rate", s.threeRates, "abc", deg);
  row.vector<4>("four", s.four, "1234", deg);
  row.vector<4>("four_rate", s.fourRates, "1234", deg);
  row.number("middle_deg", rad2deg(s.middle));
  row.flag("lamp_70", rad2deg(s.middle) > kLampDeg);
  row.flag("coarse_align_85", rad2deg(s.middle) > kCoarseAlignDeg);
  row.flag("lock", s.threeLocked);
  return row;
}

void runPlatform(const PlatformOptions& opt) {
  PlatformSettings settings = platformSettings(opt);
  const Timing timing = readTiming(opt.run);
  if (timing.h > kMaxPlatformStep) {
    throw UsageError("--step must be at most 0.1 s for the servo, got " + opt.run.step);
  }
  settings.step = timing.h;
  SampleWriter writer(opt.run.json);
  PlatformSimulation sim(settings);
  for (long n = 0; n <= timing.steps; ++n) {
    if (n > 0) sim.step();
    if (isPrinted(n, timing)) writer.write(platformRow(sim.sample()));
  }
  writer.finish();
}

// --- registration -----------------------------------------------------------------------------

void addRatesCommand(CLI::App* simulate) {
  auto opt = std::make_shared<RatesOptions>();
  CLI::App* cmd = simulate->add_subcommand(
      "rates",
      "Constant body rates integrated three ways: exact, quaternion RK4, Euler-angle RK4.");
  cmd->add_option("--omega", opt->omega,
                  "P Q R: body angular velocity, deg/s (rad/s with --radians)")
      ->expected(3)
      ->required();
  cmd->add_flag("--radians", opt->radians, "ω in rad/s and angles in radians, in and out");
  cmd->add_option("--start", opt->start, "SEQ A B C: the start as Euler angles, any of the 24 SEQ")
      ->expected(4)
      ->required();
  addRunOptions(cmd, opt->run);
  cmd->footer(R"(COLUMNS (CSV; JSON has the same names, vectors as arrays)
  t                       time, s
  q_ref_1..4              the reference, q ⊗ exp(ωh/2) each step (scalar last, as integrated)
  q_rk4_1..4              RK4 on q̇ = ½ q ⊗ (ω, 0), renormalised each step
  euler_int_a,b,c         RK4 on the Euler-rate equations (not wrapped)
  euler_ref_a,b,c         the reference read back as Euler angles (canonical ranges)
  rate_a,b,c              the reference's Euler rates; empty (JSON null) at gimbal lock
  beta                    the reference's middle angle
  err_rk4_deg             angle of q_ref* ⊗ q_rk4, degrees
  err_euler_deg           the same for the attitude of euler_int
  lock                    1 when the reference is at gimbal lock
  euler_failed            1 once a stage of the Euler RK4 landed on the lock; from then on
                          euler_int keeps its last angles
Angles in degrees (rates in deg/s), radians with --radians.

EXAMPLE
  Pitching through β = 90° with a little roll and yaw, a coarse 0.1 s step:
    gimbal-lab simulate rates --omega 0.01 10 0.01 --start ZYX 0 80 0 --step 0.1 --duration 2)");
  cmd->callback([opt] { runRates(*opt); });
}

void addControlCommand(CLI::App* simulate) {
  auto opt = std::make_shared<ControlOptions>();
  CLI::App* cmd = simulate->add_subcommand(
      "control", "Quaternion attitude control u = -K_d ω - k ε_e, with its Lyapunov function.");
  cmd->add_option("--inertia", opt->inertia, "I1 I2 I3: principal moments of inertia (> 0)")
      ->expected(3)
      ->required();
  cmd->add_option("--k", opt->k, "the attitude gain k (> 0)")->required();
  cmd->add_option("--kd", opt->kd, "D1 [D2 D3]: the rate gain K_d = D1·1, or diag(D1, D2, D3)")
      ->expected(1, 3)
      ->required();
  cmd->add_option("--start", opt->start, "KIND NUMBERS...: the start attitude (see KINDS)")
      ->expected(4, 5)
      ->required();
  cmd->add_option("--start-rates", opt->startRates, "P Q R: body rates at the start, rad/s")
      ->expected(3);
  cmd->add_option("--desired", opt->desired, "KIND NUMBERS...: the target (default: identity)")
      ->expected(4, 5);
  cmd->add_option("--law", opt->law, "plain (u = -K_d ω - k ε_e) | sign-eta (k·sign(η_e)·ε_e)")
      ->required();
  addRunOptions(cmd, opt->run);
  cmd->footer(R"(KINDS
  axis-angle X Y Z DEG    the axis need not be unit length
  quaternion E1 E2 E3 E4  scalar last; normalised if its norm is within 0.01 of 1
  euler:SEQ A B C         any of the 24 sequence strings, degrees

COLUMNS (CSV; JSON has the same names, vectors as arrays)
  t                       time, s
  q_1..4                  the attitude (scalar last)
  q_e_1..4                the error q_d* ⊗ q
  omega_1..3              body rates, rad/s
  u_1..3                  the control torque
  V, V_dot                V = ½ωᵀIω + k[ε_eᵀε_e + (η_e - 1)²] (η_e - sign(η_e) with sign-eta)
                          and V̇ = -ωᵀK_dω
  eta_e                   η_e
  angle_turned_deg        ∫|ω| dt so far, degrees
JSON ends with "summary": {"angle_turned_deg", "final_error_deg", "max_V_increase"}.

EXAMPLE
  docs/math.md §5: 350° about z; the plain law unwinds through about 353°, sign-eta turns 10°:
    gimbal-lab simulate control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle 0 0 1 350 \
        --law plain --step 0.01 --duration 40 --every 100 --json)");
  cmd->callback([opt] { runControl(*opt); });
}

void addInterpolateCommand(CLI::App* simulate) {
  auto opt = std::make_shared<InterpolateOptions>();
  CLI::App* cmd = simulate->add_subcommand(
      "interpolate", "From A to B three ways: linear in the Euler angles, slerp and nlerp.");
  cmd->add_option("--from", opt->from, "euler:SEQ A B C: attitude A, degrees")
      ->expected(4)
      ->required();
  cmd->add_option("--to", opt->to, "euler:SEQ A B C: attitude B, in the same SEQ")
      ->expected(4)
      ->required();
  cmd->add_option("--samples", opt->samples, "N: samples from s = 0 to 1, both ends included")
      ->required();
  cmd->add_flag("--long-way", opt->longWay,
                "do not flip q_B to q_A's hemisphere: slerp and nlerp may go the long way");
  addFormatOptions(cmd, opt->csv, opt->json);
  cmd->footer(R"(COLUMNS (CSV; JSON has the same names, vectors as arrays)
  s                       the path parameter, 0 at A to 1 at B
  q_euler_1..4            fromEuler of the linearly mixed angles (scalar last)
  q_slerp_1..4            slerp, a constant-rate turn about one axis
  q_nlerp_1..4            nlerp, the normalised straight line between the quaternions
  omega_*_deg             |ω| per unit of s, degrees (slerp's is constant: the angle it turns)
  to_go_*_deg             the angle from the path's attitude to B, degrees in [0, 180]
  length_*_deg            the angle turned so far, the integral of |ω|; the last row's is the
                          path's length
JSON ends with "summary": {"shortest_deg", "flipped", "length_deg": {"euler", "slerp", "nlerp"}}.

EXAMPLE
  Near lock: 20° apart, yet the Euler angles differ by 180° in α and γ:
    gimbal-lab simulate interpolate --from euler:ZYX 30 80 20 --to euler:ZYX -150 80 -160 \
        --samples 5)");
  cmd->callback([opt] { runInterpolate(*opt); });
}

void addPlatformCommand(CLI::App* simulate) {
  auto opt = std::make_shared<PlatformOptions>();
  CLI::App* cmd = simulate->add_subcommand(
      "platform",
      "Three gimbals against four keeping an inertial cluster fixed as the vehicle turns.");
  cmd->add_option("--path", opt->path, "pitch-over | barrel-roll | tumble | rates")->required();
  cmd->add_option("--omega", opt->omega, "P Q R: constant body rates, deg/s, for --path rates")
      ->expected(3);
  cmd->add_option("--servo-limit", opt->servoLimit,
                  "the four-gimbal outer roll's rate limit, deg/s (default 60)");
  addRunOptions(cmd, opt->run);
  cmd->footer(R"(PATHS (docs/math.md §6)
  pitch-over              from level, nose up at 10 deg/s with a 0.3 deg/s yaw
  barrel-roll             nose 80 deg up, rolling at 30 deg/s while pitching 5 deg/s
  tumble                  torque-free, I = diag(1, 2, 3), spun about the middle axis
  rates                   constant body rates --omega P Q R from level

COLUMNS (CSV; JSON has the same names, vectors as arrays)
  t                       time, s
  q_1..4                  the vehicle in the cluster frame (scalar last)
  omega_1..3              its body rates, deg/s
  three_a,b,c             three gimbals: inner (azimuth, about the cluster's z), middle
                          (pitch), outer (roll, about the vehicle's x), deg, tracked
  three_rate_a,b,c        their rates, deg/s; empty (JSON null) at lock
  four_1..4               four gimbals: outer roll, pitch, inner roll, azimuth, deg
  four_rate_1..4          their rates, deg/s (the outer roll's is the servo's command)
  middle_deg              the middle angle's distance from 0, deg in [0, 90]
  lamp_70                 1 past 70 deg: Apollo's GIMBAL LOCK lamp
  coarse_align_85         1 past 85 deg: where Apollo's computer forced a coarse align
  lock                    1 at 90 deg: the three gimbals at lock

EXAMPLE
  The three gimbals' rates peak at 333 deg/s passing 1.7 deg from the vertical; the four's
  outer roll slews at its 60 deg/s limit and the inner roll stays within 6 deg:
    gimbal-lab simulate platform --path pitch-over --duration 18 --step 0.01 --every 100)");
  cmd->callback([opt] { runPlatform(*opt); });
}

}  // namespace

void addSimulateCommand(CLI::App& app) {
  CLI::App* simulate = app.add_subcommand(
      "simulate",
      "Simulate rate kinematics (rates), attitude control (control), interpolation "
      "(interpolate) or inertial platforms (platform); CSV or JSON.");
  simulate->require_subcommand(1);
  simulate->footer(
      R"(Run 'gimbal-lab simulate rates --help' (or control, interpolate, platform) for the columns.

EXAMPLES
  The Euler-angle integration breaks down passing near β = 90°, the quaternion does not:
    gimbal-lab simulate rates --omega 0.01 10 0.01 --start ZYX 0 80 0 --step 0.1 --duration 2
  docs/math.md §5, unwinding: the plain law turns through about 353°, sign-eta through 10°:
    gimbal-lab simulate control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle 0 0 1 350 \
        --law sign-eta --step 0.01 --duration 40 --every 100 --json)");
  addRatesCommand(simulate);
  addControlCommand(simulate);
  addInterpolateCommand(simulate);
  addPlatformCommand(simulate);
}

}  // namespace gimbal::cli
