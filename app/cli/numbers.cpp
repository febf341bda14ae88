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
  // strtod also reports ERANGE for underflow (1e-310 is subnormal, 1e-400 becomes 0); only
  // overflow to ±inf is an error.
  if (std::isinf(value) && errno == ERANGE) {
    throw UsageError("'" + text + "' is too large for a double (beyond ±1.8e308)");
  }
  if (!std::isfinite(value)) throw UsageError("'" + text + "' is not a finite number");
  return value;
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
