// Whole `gimbal-lab snapshot` processes, timed as a user sees them: one snapshot at
// 1280×720 with the panels, and a 90-frame sweep (frames per second). Each iteration also
// times two floors for the same work, so the ratios mean something on a machine whose speed
// moves between runs (gimbal-snapshot-floor: the same context, read-back and PNG, nothing
// drawn): `x_floor` is the snapshot's time over the project's floor (its 4x framebuffer
// cleared and resolved), `x_bare` over the bare one (a single-sampled framebuffer cleared).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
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

// Seconds that `program args` takes; a failure stops the benchmark with its message.
double timedRun(benchmark::State& state, const char* program,
                const std::vector<std::string>& args) {
  const auto start = std::chrono::steady_clock::now();
  const gimbal::test::CommandResult r = gimbal::test::runCommand(program, args);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (r.exitCode != 0) state.SkipWithError(r.err.c_str());
  return seconds;
}

// Times `snapshotArgs` (the iteration's time) against the floors for `frames` frames.
void againstFloor(benchmark::State& state, const std::vector<std::string>& snapshotArgs,
                  int frames) {
  std::vector<std::string> floorArgs = {(outputDir() / "floor-").string(), "1280", "720",
                                        std::to_string(frames)};
  std::vector<std::string> bareArgs = floorArgs;
  bareArgs.push_back("0");
  double floor = 0.0, bare = 0.0, snapshot = 0.0;
  for (auto _ : state) {
    floor += timedRun(state, FLOOR_EXE, floorArgs);
    bare += timedRun(state, FLOOR_EXE, bareArgs);
    const double seconds = timedRun(state, GIMBAL_LAB_EXE, snapshotArgs);
    snapshot += seconds;
    state.SetIterationTime(seconds);
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["floor_ms"] = 1000.0 * floor / iterations;
  state.counters["bare_ms"] = 1000.0 * bare / iterations;
  state.counters["x_floor"] = snapshot / floor;
  state.counters["x_bare"] = snapshot / bare;
}

void SnapshotProcess_1280x720_UI(benchmark::State& state) {
  againstFloor(state,
               {"snapshot", "--preset", "gunner-25", "-o", (outputDir() / "one.png").string()}, 1);
}

constexpr int kSweepFrames = 90;

void Sweep90Frames_1280x720_UI(benchmark::State& state) {
  againstFloor(state,
               {"snapshot", "--preset", "gunner-25", "--sweep", "elevation:0:89:1", "-o",
                (outputDir() / "sweep").string()},
               kSweepFrames);
  state.counters["fps"] =
      benchmark::Counter(kSweepFrames, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(SnapshotProcess_1280x720_UI)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(5)
    ->Repetitions(3)
    ->ReportAggregatesOnly(true);
BENCHMARK(Sweep90Frames_1280x720_UI)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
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
