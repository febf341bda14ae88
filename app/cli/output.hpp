// Standard output as the commands write it. Everything they print goes through print(), so
// that the first write that fails ends the command with one line ("cannot write the output:
// No space left on device") and a non-zero status, as cat and sort do, instead of status 0
// and a cut file.
#pragma once

#include <string>
#include <string_view>

namespace gimbal::cli {

// Run first in main. A standard stream that was closed (`>&-`) is opened onto /dev/null for
// reading, so that no file the command opens later takes its descriptor and receives its
// output; writes to it then fail as writes to a closed stream do (EBADF).
void guardStandardStreams();

// Adds `text` to the output; it is written once enough waits. Throws RuntimeFailure when a
// write fails.
void print(std::string_view text);

// Writes what waits. Throws RuntimeFailure when a write fails.
void flushOutput();

// From now on what the commands print is kept, not written, until takeCapturedOutput():
// how the fuzzers read a command's output without a file descriptor.
void captureOutput();
std::string takeCapturedOutput();

}  // namespace gimbal::cli
