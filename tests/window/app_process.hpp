// A gimbal-lab window running as a child process while a test drives it with xdotool:
// started with extra or removed environment variables, output captured to files, and
// waited for with a timeout.
#pragma once

#include <sys/types.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gimbal::test {

struct Environment {
  std::map<std::string, std::string> set;
  std::vector<std::string> unset;
};

class AppProcess {
 public:
  // Starts `program args...`; stdout and stderr go to `outputPrefix`.out / .err.
  AppProcess(const std::string& program, const std::vector<std::string>& args,
             const Environment& env, const std::string& outputPrefix);
  ~AppProcess();  // kills the child if it still runs
  AppProcess(const AppProcess&) = delete;
  AppProcess& operator=(const AppProcess&) = delete;

  pid_t pid() const { return pid_; }
  // The exit status (128 + signal if killed), or nullopt if it did not end in time.
  std::optional<int> waitFor(double seconds);
  std::string out() const;
  std::string err() const;
  // User + system CPU time so far, in seconds, from /proc/<pid>/stat.
  double cpuSeconds() const;

 private:
  pid_t pid_ = -1;
  bool reaped_ = false;
  std::string outPath_, errPath_;
};

// Runs `program` (an absolute path) to completion; returns its exit status.
int run(const std::string& program, const std::vector<std::string>& args,
        std::string* output = nullptr);

std::string readText(const std::string& path);
void writeText(const std::string& path, const std::string& text);

}  // namespace gimbal::test
