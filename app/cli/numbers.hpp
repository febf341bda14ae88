// Reading and printing numbers on the command line.
#pragma once

#include <initializer_list>
#include <string>

#include "text/number_text.hpp"

namespace gimbal::cli {

// A finite decimal number, or UsageError naming the offending text (covers "abc", "1x",
// "nan", "inf", and "1e400", which no double holds). Subnormals such as 1e-310 are numbers,
// and a value too small even for those, such as 1e-400, is read as 0.
double parseFiniteNumber(const std::string& text);

// Numbers in aligned columns, each formatNumber'd (text/number_text.hpp) and right-aligned.
std::string formatRow(std::initializer_list<double> values);

}  // namespace gimbal::cli
