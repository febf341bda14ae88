// A fixture for tests that run `gimbal-lab snapshot` as a process: a temporary directory of
// its own for the files it writes, removed after each test.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace gimbal::test {

class SnapshotFixture : public ::testing::Test {
 protected:
  explicit SnapshotFixture(const std::string& name)
      : dir(std::filesystem::temp_directory_path() /
            ("gimbal-" + name + "-test-" + std::to_string(getpid()))) {}
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }

  std::string path(const std::string& name) const { return (dir / name).string(); }

  CommandResult snapshot(std::vector<std::string> args) const {
    args.insert(args.begin(), "snapshot");
    return runCommand(GIMBAL_LAB_EXE, args);
  }

  const std::filesystem::path dir;
};

}  // namespace gimbal::test
