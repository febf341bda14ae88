// `gimbal-lab simulate rates`, `control`, `interpolate` and `platform`: the rate-kinematics
// comparison, the attitude-control lab, the three interpolations and the two platforms, as
// CSV or JSON samples.
#pragma once

#include "cli/command_mode.hpp"

namespace CLI {
class App;
}

namespace gimbal::cli {

// Registers the `simulate` subcommand and its `rates`, `control`, `interpolate`
// and `platform` subcommands on `app`. They throw UsageError on bad input, before anything is
// printed.
void addSimulateCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace gimbal::cli
