// A fuzzer's input as a command line: the arguments one a line, after `prefix`
// ("gimbal-lab", and the command when the target fuzzes one). For fuzz_convert and
// fuzz_commands.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gimbal::fuzz {

inline std::vector<std::string> argumentsOf(std::vector<std::string> prefix,
                                            const std::uint8_t* data, std::size_t size) {
  std::string arg;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') {
      prefix.push_back(arg);
      arg.clear();
    } else {
      arg += static_cast<char>(data[i]);
    }
  }
  if (!arg.empty()) prefix.push_back(arg);
  return prefix;
}

// argv for CLI11: pointers into `args`, which must outlive it.
inline std::vector<char*> argvOf(std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return argv;
}

}  // namespace gimbal::fuzz
