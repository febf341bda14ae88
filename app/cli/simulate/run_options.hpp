// What every `simulate` run takes: the time step and duration, which steps it prints, and
// CSV or JSON.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace gimbal::cli::simulate {

struct RunOptions {
  std::string step;
  std::string duration;
  long every = 1;
  bool csv = false;
  bool json = false;
};

// --csv | --json.
void addFormatOptions(CLI::App* cmd, bool& csv, bool& json);
// --step, --duration, --every and the format.
void addRunOptions(CLI::App* cmd, RunOptions& run);

struct Timing {
  double h;
  long steps;
  long every;
};

// h, T and the number of steps (the last may overshoot T by less than h), and --every, checked.
Timing readTiming(const RunOptions& run);

// Steps 0, N, 2N, ... and the last one.
inline bool isPrinted(long n, const Timing& timing) {
  return n % timing.every == 0 || n == timing.steps;
}

}  // namespace gimbal::cli::simulate
