// The two ways a command fails. main prints the message as one line on stderr, before
// anything is written to stdout, and exits with the status below.
#pragma once

#include <stdexcept>

namespace gimbal::cli {

// Bad input: a wrong option, number, file or range. Exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
constexpr int kUsageExitCode = 2;

// The input was fine but the machine could not do it, e.g. no GL backend works. Status 1.
struct RuntimeFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
constexpr int kRuntimeExitCode = 1;

}  // namespace gimbal::cli
