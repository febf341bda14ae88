#include "core/platform.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "cli/errors.hpp"
#include "cli/numbers.hpp"
#include "cli/simulate/commands.hpp"
#include "cli/simulate/inputs.hpp"
#include "cli/simulate/run_options.hpp"
#include "cli/simulate/samples.hpp"
#include "text/printable.hpp"

namespace gimbal::cli::simulate {
namespace {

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
      throw UsageError("unknown --path " + quoteValue(opt.path) +
                       "; valid: pitch-over, barrel-roll, tumble, rates");
    }
    if (!opt.omega.empty()) throw UsageError("--omega goes with --path rates only");
    settings = found->settings;
  }
  const double limit = parseFiniteNumber(opt.servoLimit);
  if (limit <= 0.0)
    throw UsageError("--servo-limit must be > 0 °/s, got " + quoteValue(opt.servoLimit));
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

void runPlatform(const PlatformOptions& opt, CommandMode mode) {
  PlatformSettings settings = platformSettings(opt);
  const Timing timing = readTiming(opt.run);
  if (timing.h > kMaxPlatformStep) {
    throw UsageError("--step must be at most 0.1 s for the servo, got " + quoteValue(opt.run.step));
  }
  settings.step = timing.h;
  if (mode == CommandMode::kCheckOnly) return;
  SampleWriter writer(opt.run.json);
  PlatformSimulation sim(settings);
  for (long n = 0; n <= timing.steps; ++n) {
    if (n > 0) sim.step();
    if (isPrinted(n, timing)) writer.write(platformRow(sim.sample()));
  }
  writer.finish();
}

}  // namespace

void addPlatformCommand(CLI::App* simulate, CommandMode mode) {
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
  cmd->callback([opt, mode] { runPlatform(*opt, mode); });
}

}  // namespace gimbal::cli::simulate
