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

// Where the child's standard output goes: captured into CommandResult::out (the default),
// into the file at `path` (opened for writing, not truncated), or nowhere: closed, as `>&-`.
struct StandardOutput {
  enum class Kind { kCaptured, kFile, kClosed } kind = Kind::kCaptured;
  std::string path;
};

// Runs `program` with `args` (no shell involved), with an empty standard input.
CommandResult runCommand(const std::string& program, const std::vector<std::string>& args,
                         const StandardOutput& output = {});

}  // namespace gimbal::test
