// `gimbal-lab convert`: between matrices, Euler angles, Euler parameters and axis–angle.
#pragma once

namespace CLI {
class App;
}

namespace gimbal::cli {

// Registers the `convert` subcommand on `app`. It throws UsageError on bad input.
void addConvertCommand(CLI::App& app);

}  // namespace gimbal::cli
