// The four `simulate` subcommands, one file each: their options, runs, rows and help.
#pragma once

#include "cli/command_mode.hpp"

namespace CLI {
class App;
}

namespace gimbal::cli::simulate {

void addRatesCommand(CLI::App* simulate, CommandMode mode);        // rates.cpp
void addControlCommand(CLI::App* simulate, CommandMode mode);      // control.cpp
void addInterpolateCommand(CLI::App* simulate, CommandMode mode);  // interpolate.cpp
void addPlatformCommand(CLI::App* simulate, CommandMode mode);     // platform.cpp

}  // namespace gimbal::cli::simulate
