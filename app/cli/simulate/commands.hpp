// The four `simulate` subcommands, one file each: their options, runs, rows and help.
#pragma once

namespace CLI {
class App;
}

namespace gimbal::cli::simulate {

void addRatesCommand(CLI::App* simulate);        // rates.cpp
void addControlCommand(CLI::App* simulate);      // control.cpp
void addInterpolateCommand(CLI::App* simulate);  // interpolate.cpp
void addPlatformCommand(CLI::App* simulate);     // platform.cpp

}  // namespace gimbal::cli::simulate
