// Runs a program as a child process and captures what it printed, for the CLI tests.
#pragma once

#include <string>
#include <vector>

namespace gimbal::test {

struct CommandResult {
  int exitCode = -1;  // the exit status, or 128 + signal number if it was killed
  std::string out;
  std::string err;
};

// Runs `program` with `args` (no shell involved), with an empty standard input.
CommandResult runCommand(const std::string& program, const std::vector<std::string>& args);

}  // namespace gimbal::test
