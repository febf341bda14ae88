#include "text/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace gimbal {

std::string numberText(double value) {
  // The fewest significant digits that read back as the same double (snprintf and strtod:
  // Emscripten 3.1.6's libc++ has no floating-point to_chars).
  char buffer[48];
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
  const double magnitude = std::abs(value);
  if (value != 0.0 && !(magnitude >= 1e-4 && magnitude < 1e6)) return buffer;  // "1e+300"
  // As typed between: "0.0001", "300000", "30.0000000001".
  const int exponent = value == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(magnitude)));
  std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, digits - 1 - exponent), value);
  return buffer;
}

std::string formatNumber(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.7f", value);
  const std::string text = buffer;
  // Rounding can leave "-0.0000000"; a sign on zero only confuses a reader.
  return text.find_first_not_of("-0.") == std::string::npos ? text.substr(text[0] == '-') : text;
}

std::string formatMeasure(double value) {
  const double magnitude = std::abs(value);
  if (magnitude == 0.0 || (magnitude >= 1e-6 && magnitude < 1e6)) return formatNumber(value);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2e", value);
  return buffer;
}

int decimalsApart(double distance, int least) {
  // One decimal more than the first that the distance reaches: 0.01 away needs three.
  if (!(distance > 0.0) || !std::isfinite(distance)) return least;
  const int needed = 1 - static_cast<int>(std::floor(std::log10(distance)));
  return std::clamp(needed, least, 10);
}

}  // namespace gimbal
