// What the `simulate` tests share: the command run as a real process, its CSV and JSON read
// back, and the comparison of printed digits with the library's doubles.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace gimbal::test {

inline CommandResult simulate(std::vector<std::string> args) {
  args.insert(args.begin(), "simulate");
  return runCommand(GIMBAL_LAB_EXE, args);
}

// "a b c" → {"a", "b", "c"}, to write a command line as it is typed.
inline std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string word; ss >> word;) out.push_back(word);
  return out;
}

inline std::size_t lineCount(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

inline nlohmann::json simulateJson(std::vector<std::string> args) {
  args.push_back("--json");
  const CommandResult r = simulate(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(r.out);
}

// A CSV table: the header's names and the rows, each cell as text.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  const std::string& cell(std::size_t row, const std::string& column) const {
    const auto it = std::find(columns.begin(), columns.end(), column);
    EXPECT_NE(it, columns.end()) << column;
    return rows.at(row).at(static_cast<std::size_t>(it - columns.begin()));
  }
  double number(std::size_t row, const std::string& column) const {
    return std::strtod(cell(row, column).c_str(), nullptr);
  }
};

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();  // a trailing empty cell
  return cells;
}

inline Csv simulateCsv(const std::vector<std::string>& args) {
  const CommandResult r = simulate(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  Csv csv;
  std::stringstream ss(r.out);
  std::string line;
  std::getline(ss, line);
  csv.columns = split(line);
  while (std::getline(ss, line)) {
    csv.rows.push_back(split(line));
    EXPECT_EQ(csv.rows.back().size(), csv.columns.size()) << line;
  }
  return csv;
}

// The printed digits read back as the library's double; the unit conversions may round.
inline void expectClose(double printed, double library, const std::string& what) {
  EXPECT_NEAR(printed, library, 1e-12 * std::max(1.0, std::abs(library))) << what;
}

inline std::vector<double> numbers(const nlohmann::json& array) {
  return array.get<std::vector<double>>();
}

}  // namespace gimbal::test
