// gimbal-lab: one executable, with subcommands.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "cli/convert.hpp"
#include "cli/errors.hpp"
#include "cli/lessons_command.hpp"
#include "cli/output.hpp"
#include "cli/simulate.hpp"
#include "cli/snapshot.hpp"
#include "cli/window_command.hpp"
#include "text/printable.hpp"

namespace {

// The flags of gimbal-lab itself, not of the window that other leading options go to.
bool topLevelFlag(const std::string& arg) {
  return arg == "-h" || arg == "--help" || arg == "--version";
}

// Whether the command draws frames: `snapshot`, `window`, or the window by default.
bool drawsFrames(int argc, char** argv) {
  if (argc < 2) return true;
  const std::string first = argv[1];
  if (topLevelFlag(first)) return false;
  return first[0] == '-' || first == "snapshot" || first == "window";
}

// llvmpipe's first frame touches ~30 MB of fresh multisample buffers; with 4 KiB pages
// that is ~15,000 page faults, a third of a snapshot's time (0.36 s → 0.22 s measured, see
// README). glibc only reads its malloc tunables at start-up, so a command that draws
// restarts itself once with transparent huge pages for malloc; GIMBAL_LAB_NO_HUGEPAGES=1
// keeps the first process (for gdb and valgrind). If the exec fails, it just goes on.
void restartWithHugePages(int argc, char** argv) {
  const char* off = std::getenv("GIMBAL_LAB_NO_HUGEPAGES");
  if ((off && *off) || !drawsFrames(argc, argv)) return;
  constexpr const char* kTunable = "glibc.malloc.hugetlb=1";
  const char* current = std::getenv("GLIBC_TUNABLES");
  if (current && std::string(current).find("glibc.malloc.hugetlb") != std::string::npos) return;
  const std::string tunables =
      current && *current ? std::string(current) + ":" + kTunable : std::string(kTunable);
  setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  execv("/proc/self/exe", argv);
}

}  // namespace

int main(int argc, char** argv) {
  gimbal::cli::guardStandardStreams();
  restartWithHugePages(argc, argv);
  CLI::App app{"Gimbal Lab: rotations, Euler angles, quaternions and gimbal lock, for teaching."};
  app.name("gimbal-lab");
  app.require_subcommand(0, 1);  // none: the window
  app.set_version_flag("--version", "gimbal-lab " GIMBAL_LAB_VERSION);
  app.footer(
      "Run 'gimbal-lab COMMAND --help' for a command's options.\n"
      "Conventions: active R (v_world = R v_body) unless --passive; quaternions scalar last\n"
      "(ε1 ε2 ε3 ε4, Hamilton products); Euler strings as in scipy (ZYX intrinsic, xyz\n"
      "extrinsic); angles in degrees unless --radians.\n\n"
      "Examples:\n"
      "  gimbal-lab convert --from matrix --to quaternion 1 0 0 0 0.5 -0.87 0 0.87 0.5\n"
      "      the lecture notes' worked example: ε = (0.50, 0, 0, 0.87)\n"
      "  gimbal-lab convert --from euler:ZYX --to all 40 90 15\n"
      "      gimbal lock at β = 90°: only α−γ = 25° is determined\n"
      "  gimbal-lab snapshot --preset gunner-90 -o zenith.png\n"
      "      the gunner's mount at the zenith, with one effective DOF");
  gimbal::cli::addConvertCommand(app);
  gimbal::cli::addSnapshotCommand(app);
  gimbal::cli::addSimulateCommand(app);
  gimbal::cli::addWindowCommand(app);
  gimbal::cli::addLessonsCommand(app);

  // Options without a command are the window's: `gimbal-lab --preset gunner-80`.
  std::vector<char*> args(argv, argv + argc);
  static char windowCommand[] = "window";
  if (argc > 1 && argv[1][0] == '-' && !topLevelFlag(argv[1])) {
    args.insert(args.begin() + 1, windowCommand);
  }
  // Every message is one line, whatever the arguments or files it quotes.
  const auto fail = [](const char* message, int status) {
    std::cerr << "gimbal-lab: " << gimbal::printable(message) << '\n';
    return status;
  };
  try {
    app.parse(static_cast<int>(args.size()), args.data());
    gimbal::cli::flushOutput();
  } catch (const CLI::ParseError& e) {
    // --help arrives as a "parse error" with exit code 0; CLI11 prints the right page.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    return fail(e.what(), gimbal::cli::kUsageExitCode);
  } catch (const gimbal::cli::UsageError& e) {
    return fail(e.what(), gimbal::cli::kUsageExitCode);
  } catch (const gimbal::cli::RuntimeFailure& e) {
    return fail(e.what(), gimbal::cli::kRuntimeExitCode);
  } catch (const std::exception& e) {
    // A failure no command foresaw (a bug): still one line and a status, never an abort.
    return fail(e.what(), gimbal::cli::kRuntimeExitCode);
  }
  return 0;
}
