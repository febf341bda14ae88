#include "cli/numbers.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli/errors.hpp"

namespace gimbal::cli {

double parseFiniteNumber(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw UsageError("'" + text + "' is not a number");
  }
  if (!std::isfinite(value) || errno == ERANGE) {
    throw UsageError("'" + text + "' is not a finite number");
  }
  return value;
}

std::string formatNumber(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.7f", value);
  const std::string text = buffer;
  // Rounding can leave "-0.0000000"; a sign on zero only confuses a reader.
  return text.find_first_not_of("-0.") == std::string::npos ? text.substr(text[0] == '-') : text;
}

std::string formatRow(std::initializer_list<double> values) {
  std::string row;
  for (double v : values) {
    const std::string number = formatNumber(v);
    row += std::string(number.size() < 12 ? 12 - number.size() : 1, ' ') + number;
  }
  return row;
}

}  // namespace gimbal::cli
