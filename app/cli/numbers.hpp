// Reading and printing numbers on the command line.
#pragma once

#include <initializer_list>
#include <string>

namespace gimbal::cli {

// A finite decimal number, or UsageError naming the offending text (covers "abc", "1x",
// "nan", "inf").
double parseFiniteNumber(const std::string& text);

// Fixed 7 decimals, −0 printed as 0, for people.
std::string formatNumber(double value);
// Numbers in aligned columns, each formatNumber'd and right-aligned.
std::string formatRow(std::initializer_list<double> values);

}  // namespace gimbal::cli
