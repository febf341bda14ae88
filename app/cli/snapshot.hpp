// `gimbal-lab snapshot`: headless PNG snapshots and sweeps.
#pragma once

#include "cli/command_mode.hpp"

namespace CLI {
class App;
}

namespace gimbal::cli {

// Registers the `snapshot` subcommand on `app`. It throws UsageError on bad input and
// RuntimeFailure when no headless backend can render.
void addSnapshotCommand(CLI::App& app, CommandMode mode = CommandMode::kRun);

}  // namespace gimbal::cli
