// What the `convert` tests share: the command run as a real process, its JSON read back, and
// comparisons with the library's matrices and quaternions.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/euler.hpp"
#include "run_command.hpp"

namespace gimbal::test {

inline CommandResult convert(std::vector<std::string> args) {
  args.insert(args.begin(), "convert");
  return runCommand(GIMBAL_LAB_EXE, args);
}

inline nlohmann::json convertJson(std::vector<std::string> args) {
  args.push_back("--json");
  const CommandResult r = convert(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

inline std::size_t lineCount(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

// Every digit of a double, so that the process reads exactly the number the test has.
inline std::string exact(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

inline Eigen::Vector4d quaternionOf(const nlohmann::json& j) {
  const auto& q = j.at("quaternion");
  return {q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>()};
}

inline Eigen::Matrix3d matrixOf(const nlohmann::json& j) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = j.at("matrix")[r][c].get<double>();
  }
  return m;
}

inline Eigen::Vector3d radiansOf(const nlohmann::json& degrees) {
  return {deg2rad(degrees[0].get<double>()), deg2rad(degrees[1].get<double>()),
          deg2rad(degrees[2].get<double>())};
}

inline double maxAbsDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

const std::vector<std::string> kSlideMatrix = {"1",     "0", "0",    "0",  "0.5",
                                               "-0.87", "0", "0.87", "0.5"};

}  // namespace gimbal::test
