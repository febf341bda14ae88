// gimbal-lab: one executable, with subcommands.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/convert.hpp"
#include "cli/snapshot.hpp"
#include "cli/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Gimbal Lab: rotations, Euler angles, quaternions and gimbal lock, for teaching."};
  app.name("gimbal-lab");
  app.require_subcommand(1);
  app.footer(
      "Run 'gimbal-lab COMMAND --help' for a command's options.\n"
      "Conventions: active R (v_world = R v_body) unless --passive; quaternions scalar last\n"
      "(ε1 ε2 ε3 ε4, Hamilton products); Euler strings as in scipy (ZYX intrinsic, xyz\n"
      "extrinsic); angles in degrees unless --radians.");
  gimbal::cli::addConvertCommand(app);
  gimbal::cli::addSnapshotCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help arrives as a "parse error" with exit code 0; CLI11 prints the right page.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
    std::cerr << "gimbal-lab: " << e.what() << '\n';
    return gimbal::cli::kUsageExitCode;
  } catch (const gimbal::cli::UsageError& e) {
    std::cerr << "gimbal-lab: " << e.what() << '\n';
    return gimbal::cli::kUsageExitCode;
  } catch (const gimbal::cli::RuntimeFailure& e) {
    std::cerr << "gimbal-lab: " << e.what() << '\n';
    return gimbal::cli::kRuntimeExitCode;
  }
  return 0;
}
