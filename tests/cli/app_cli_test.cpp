// gimbal-lab's own flags, run as a real process: --version and --help.
#include <gtest/gtest.h>

#include "run_command.hpp"

namespace gimbal::test {
namespace {

TEST(GimbalLab, VersionPrintsTheProjectsVersionAndExitsZero) {
  const CommandResult r = runCommand(GIMBAL_LAB_EXE, {"--version"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "gimbal-lab " GIMBAL_LAB_VERSION "\n");
  EXPECT_EQ(r.err, "");
}

TEST(GimbalLab, HelpListsEveryCommand) {
  const CommandResult r = runCommand(GIMBAL_LAB_EXE, {"--help"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  for (const char* command : {"convert", "snapshot", "simulate", "window", "lessons"}) {
    EXPECT_NE(r.out.find(command), std::string::npos) << command << " in:\n" << r.out;
  }
}

}  // namespace
}  // namespace gimbal::test
