#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "cli/errors.hpp"
#include "cli/numbers.hpp"
#include "cli/simulate/commands.hpp"
#include "cli/simulate/inputs.hpp"
#include "cli/simulate/run_options.hpp"
#include "cli/simulate/samples.hpp"
#include "core/attitude.hpp"
#include "text/printable.hpp"

namespace gimbal::cli::simulate {
namespace {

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

void runControl(const ControlOptions& opt, CommandMode mode) {
  RigidBody body;
  const std::vector<double> inertia = positiveNumbers("--inertia", opt.inertia);
  body.inertia = Eigen::Vector3d(inertia[0], inertia[1], inertia[2]).asDiagonal();

  AttitudeController controller;
  controller.k = parseFiniteNumber(opt.k);
  if (controller.k <= 0.0) throw UsageError("--k must be > 0, got " + quoteValue(opt.k));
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
  const double longest = longestStableStep(body, controller, start);
  if (timing.h > longest) {
    throw UsageError(
        "--step " + quoteValue(opt.run.step) + " is too long for this body and these gains: " +
        "RK4 needs h·λ_max <= " + numberText(kRk4StableProduct) +
        ", λ_max = " + formatMeasure(fastestClosedLoopRate(body, controller, start)) +
        " 1/s (docs/math.md §5); the longest step that works is " + formatMeasure(longest) + " s");
  }

  if (mode == CommandMode::kCheckOnly) return;
  SampleWriter writer(opt.run.json);
  AttitudeSimulation sim(body, controller, start, timing.h);
  for (long n = 0; n <= timing.steps; ++n) {
    if (n > 0) sim.step();
    if (!sim.sample().finite()) throw RuntimeFailure(notFinite(sim.sample().t));
    if (isPrinted(n, timing)) writer.write(controlRow(sim.sample()));
  }
  const SimulationSample& last = sim.sample();
  writer.finish({{"angle_turned_deg", rad2deg(last.angleTurned)},
                 {"final_error_deg", rad2deg(last.qe.toAxisAngle().angle)},
                 {"max_V_increase", sim.maxLyapunovIncrease()}});
}

}  // namespace

void addControlCommand(CLI::App* simulate, CommandMode mode) {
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
  cmd->callback([opt, mode] { runControl(*opt, mode); });
}

}  // namespace gimbal::cli::simulate
