#include "cli/simulate/run_options.hpp"

#include <CLI/CLI.hpp>

#include "cli/errors.hpp"
#include "cli/numbers.hpp"
#include "cli/simulate/samples.hpp"
#include "core/attitude.hpp"
#include "text/printable.hpp"

namespace gimbal::cli::simulate {
namespace {

// 10⁶ steps take a few seconds at the most, printed whole (README, `simulate`'s costs); more
// is a typo, not a lesson.
constexpr double kMaxSteps = 1e6;

}  // namespace

void addFormatOptions(CLI::App* cmd, bool& csv, bool& json) {
  auto* csvFlag = cmd->add_flag("--csv", csv, "CSV with a header row (the default)");
  cmd->add_flag("--json", json, "one JSON object, {\"samples\": [...]}")->excludes(csvFlag);
}

void addRunOptions(CLI::App* cmd, RunOptions& run) {
  cmd->add_option("--step", run.step, "the time step h, seconds (> 0)")->required();
  cmd->add_option("--duration", run.duration, "the time T to simulate, seconds (> 0)")->required();
  cmd->add_option("--every", run.every, "print every Nth step (default 1); the last is printed too")
      ->check(wholeNumber<long>());
  addFormatOptions(cmd, run.csv, run.json);
}

Timing readTiming(const RunOptions& run) {
  const double h = parseFiniteNumber(run.step);
  const double duration = parseFiniteNumber(run.duration);
  if (h <= 0.0) throw UsageError("--step must be > 0 seconds, got " + quoteValue(run.step));
  if (duration <= 0.0)
    throw UsageError("--duration must be > 0 seconds, got " + quoteValue(run.duration));
  if (run.every < 1) throw UsageError("--every must be >= 1, got " + std::to_string(run.every));
  const double steps = stepCount(h, duration);
  if (steps > kMaxSteps) {
    throw UsageError("--duration / --step is " + numberText(steps) +
                     " steps; at most 1000000 are allowed");
  }
  return {h, static_cast<long>(steps), run.every};
}

}  // namespace gimbal::cli::simulate
