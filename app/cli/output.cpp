#include "cli/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "cli/errors.hpp"

namespace gimbal::cli {
namespace {

// Small enough that a run into a full disk stops after a few rows, large enough that a run
// of millions of rows makes few system calls.
constexpr std::size_t kFlushBytes = 16 * 1024;

std::string& waiting() {
  static std::string text;
  return text;
}

bool capturing = false;

}  // namespace

void guardStandardStreams() {
  for (int fd : {STDIN_FILENO, STDOUT_FILENO, STDERR_FILENO}) {
    if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) continue;
    // open takes the lowest free descriptor: this one, as the lower ones are open by now.
    ::open("/dev/null", O_RDONLY);
  }
}

void print(std::string_view text) {
  waiting().append(text);
  if (waiting().size() >= kFlushBytes && !capturing) flushOutput();
}

void flushOutput() {
  if (capturing) return;
  std::string& text = waiting();
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      text.clear();
      throw RuntimeFailure(std::string("cannot write the output: ") + std::strerror(error));
    }
    done += static_cast<std::size_t>(n);
  }
  text.clear();
}

void captureOutput() { capturing = true; }

std::string takeCapturedOutput() {
  std::string text;
  text.swap(waiting());
  return text;
}

}  // namespace gimbal::cli
