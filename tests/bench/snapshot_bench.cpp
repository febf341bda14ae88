// Whole `gimbal-lab snapshot` processes, timed as a user sees them: one snapshot at
// 1280×720 with the panels, and a 90-frame sweep (frames per second).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& outputDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("gimbal-bench-" + std::to_string(getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void run(benchmark::State& state, const std::vector<std::string>& args) {
  const gimbal::test::CommandResult r = gimbal::test::runCommand(GIMBAL_LAB_EXE, args);
  if (r.exitCode != 0) state.SkipWithError(r.err.c_str());
}

void SnapshotProcess_1280x720_UI(benchmark::State& state) {
  const std::string out = (outputDir() / "one.png").string();
  for (auto _ : state) run(state, {"snapshot", "--preset", "gunner-25", "-o", out});
}

constexpr int kSweepFrames = 90;

void Sweep90Frames_1280x720_UI(benchmark::State& state) {
  const std::string out = (outputDir() / "sweep").string();
  for (auto _ : state) {
    run(state, {"snapshot", "--preset", "gunner-25", "--sweep", "elevation:0:89:1", "-o", out});
  }
  state.counters["fps"] =
      benchmark::Counter(kSweepFrames, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(SnapshotProcess_1280x720_UI)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(5)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(Sweep90Frames_1280x720_UI)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fs::remove_all(outputDir());
}
