#include "run_command.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

extern char** environ;

namespace gimbal::test {
namespace {

struct Pipe {
  int fd[2];
  Pipe() {
    if (pipe(fd) != 0) throw std::runtime_error("pipe failed");
  }
};

}  // namespace

CommandResult runCommand(const std::string& program, const std::vector<std::string>& args,
                         const StandardOutput& output) {
  Pipe out, err;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, out.fd[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err.fd[1], 2);
  for (const Pipe* p : {&out, &err}) {
    posix_spawn_file_actions_addclose(&actions, p->fd[0]);
    posix_spawn_file_actions_addclose(&actions, p->fd[1]);
  }
  // After the pipe's dup2, so that this replaces it; the parent then reads nothing.
  switch (output.kind) {
    case StandardOutput::Kind::kCaptured:
      break;
    case StandardOutput::Kind::kFile:
      posix_spawn_file_actions_addopen(&actions, 1, output.path.c_str(), O_WRONLY, 0);
      break;
    case StandardOutput::Kind::kClosed:
      posix_spawn_file_actions_addclose(&actions, 1);
      break;
  }
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out.fd[1]);
  close(err.fd[1]);
  if (spawned != 0) {
    close(out.fd[0]);
    close(err.fd[0]);
    throw std::runtime_error("cannot start " + program);
  }

  // Drain both pipes together so that neither can fill up and stall the child.
  CommandResult result;
  pollfd fds[2] = {{out.fd[0], POLLIN, 0}, {err.fd[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open = 2;
  while (open > 0) {
    poll(fds, 2, -1);
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP))) continue;
      char buffer[4096];
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open;
      }
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

}  // namespace gimbal::test
