// `gimbal-lab simulate`: every number comes from core/ (rate_comparison, attitude,
// interpolation, platform); these files only parse, check and write the samples.
#include "cli/simulate.hpp"

#include <CLI/CLI.hpp>

#include "cli/simulate/commands.hpp"

namespace gimbal::cli {

void addSimulateCommand(CLI::App& app, CommandMode mode) {
  CLI::App* command = app.add_subcommand(
      "simulate",
      "Simulate rate kinematics (rates), attitude control (control), interpolation "
      "(interpolate) or inertial platforms (platform); CSV or JSON.");
  command->require_subcommand(1);
  command->footer(
      R"(Run 'gimbal-lab simulate rates --help' (or control, interpolate, platform) for the columns.

EXAMPLES
  The Euler-angle integration breaks down passing near β = 90°, the quaternion does not:
    gimbal-lab simulate rates --omega 0.01 10 0.01 --start ZYX 0 80 0 --step 0.1 --duration 2
  docs/math.md §5, unwinding: the plain law turns through about 353°, sign-eta through 10°:
    gimbal-lab simulate control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle 0 0 1 350 \
        --law sign-eta --step 0.01 --duration 40 --every 100 --json)");
  simulate::addRatesCommand(command, mode);
  simulate::addControlCommand(command, mode);
  simulate::addInterpolateCommand(command, mode);
  simulate::addPlatformCommand(command, mode);
}

}  // namespace gimbal::cli
