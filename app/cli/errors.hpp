// Bad input on the command line: main prints the message as one line on stderr and
// exits with status 2, before anything is written to stdout.
#pragma once

#include <stdexcept>

namespace gimbal::cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The exit status for bad input, as the README documents.
constexpr int kUsageExitCode = 2;

}  // namespace gimbal::cli
