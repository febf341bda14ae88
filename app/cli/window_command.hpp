// `gimbal-lab window` (and `gimbal-lab` with no command): the interactive window.
#pragma once

namespace CLI {
class App;
}

namespace gimbal::cli {

// Registers the `window` subcommand on `app`, and makes it what `gimbal-lab` alone runs.
// Bad options throw UsageError; with no display it prints window::kNoDisplayMessage and
// exits with status 2.
void addWindowCommand(CLI::App& app);

}  // namespace gimbal::cli
