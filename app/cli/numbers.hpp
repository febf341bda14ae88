// Reading and printing numbers on the command line.
#pragma once

#include <CLI/CLI.hpp>
#include <initializer_list>
#include <limits>
#include <string>

#include "text/number_text.hpp"

namespace gimbal::cli {

// A finite decimal number, or UsageError naming the offending text (covers "abc", "1x",
// "nan", "inf", and "1e400", which no double holds). Subnormals such as 1e-310 are numbers,
// and a value too small even for those, such as 1e-400, is read as 0.
double parseFiniteNumber(const std::string& text);

// A CLI11 check for an option read into an integer of `range` (its min and max): decimal
// digits with an optional '-', nothing else, and a value the integer holds. CLI11's own
// conversion takes "0x10" and " 7" and saturates 99999999999999999999.
CLI::Validator wholeNumber(long long min, long long max);
template <class Integer>
CLI::Validator wholeNumber() {
  return wholeNumber(std::numeric_limits<Integer>::min(), std::numeric_limits<Integer>::max());
}

// Numbers in aligned columns, each formatNumber'd (text/number_text.hpp) and right-aligned.
std::string formatRow(std::initializer_list<double> values);

}  // namespace gimbal::cli
