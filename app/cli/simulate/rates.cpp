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
#include "core/kinematics.hpp"
#include "core/rate_comparison.hpp"
#include "text/printable.hpp"

namespace gimbal::cli::simulate {
namespace {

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
  row.vector<3>("axis_int", s.axisIntegrated, "123");
  row.number("angle_int", s.angleIntegrated * unit);
  row.number("err_axis_angle_deg", s.errAxisAngleDeg);
  row.flag("lock", s.referenceAtLock());
  row.flag("euler_failed", s.eulerFailedAt.has_value());
  row.flag("axis_angle_failed", s.axisAngleFailedAt.has_value());
  return row;
}

void runRates(const RatesOptions& opt, CommandMode mode) {
  const double toRad = opt.radians ? 1.0 : deg2rad(1.0);
  RateComparison settings;
  settings.omega = vector3(opt.omega) * toRad;
  settings.sequence = readSequence(opt.start[0]);
  settings.startAngles =
      vector3(std::vector<std::string>(opt.start.begin() + 1, opt.start.end())) * toRad;
  const Eigen::Vector3d startDeg = settings.startAngles / deg2rad(1.0);
  checkAngles("--start", {startDeg[0], startDeg[1], startDeg[2]});
  const Timing timing = readTiming(opt.run);
  settings.step = timing.h;
  const double longest = longestStableStep(settings.omega);
  if (timing.h > longest) {
    throw UsageError("--step " + quoteValue(opt.run.step) +
                     " is too long for |ω| = " + formatMeasure(settings.omega.norm() / toRad) +
                     (opt.radians ? " rad/s" : " °/s") +
                     ": RK4 on eq. 9 needs h·|ω|/2 <= " + numberText(kRk4StableProduct) +
                     " (docs/math.md §4); the longest step that works is " +
                     formatMeasure(longest) + " s");
  }

  if (mode == CommandMode::kCheckOnly) return;
  SampleWriter writer(opt.run.json);
  RateStepper stepper(settings);
  for (long n = 0; n <= timing.steps; ++n) {
    if (n > 0) stepper.step();
    const RateSample sample = stepper.sample();
    if (!sample.finite()) throw RuntimeFailure(notFinite(sample.t));
    if (isPrinted(n, timing)) writer.write(rateRow(sample, opt.radians));
  }
  writer.finish();
}

}  // namespace

void addRatesCommand(CLI::App* simulate, CommandMode mode) {
  auto opt = std::make_shared<RatesOptions>();
  CLI::App* cmd = simulate->add_subcommand(
      "rates",
      "Constant body rates integrated four ways: exact, quaternion RK4, Euler-angle RK4, "
      "axis-angle RK4.");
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
  axis_int_1..3, angle_int  RK4 on the axis-angle rates ȧ = ½[a× − cot(φ/2) a×a×]ω,
                          φ̇ = aᵀω from the start's axis and angle, the axis renormalised
  err_axis_angle_deg      the angle of q_ref* ⊗ q for axis_int, angle_int
  lock                    1 when the reference is at gimbal lock
  euler_failed            1 once a stage of the Euler RK4 landed on the lock; from then on
                          euler_int keeps its last angles
  axis_angle_failed       1 once a stage of the axis-angle RK4 landed on φ = 0 (sin(φ/2) = 0,
                          where the axis is undefined: at once for a start at the identity)
Angles in degrees (rates in deg/s), radians with --radians.

EXAMPLE
  Pitching through β = 90° with a little roll and yaw, a coarse 0.1 s step:
    gimbal-lab simulate rates --omega 0.01 10 0.01 --start ZYX 0 80 0 --step 0.1 --duration 2)");
  cmd->callback([opt, mode] { runRates(*opt, mode); });
}

}  // namespace gimbal::cli::simulate
