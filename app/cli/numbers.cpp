#include "cli/numbers.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cli/errors.hpp"
#include "text/printable.hpp"

namespace gimbal::cli {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// [+-]digits[.digits][(e|E)[+-]digits], with digits on at least one side of the point: what
// a person types. strtod alone also takes leading spaces, hexadecimal ("0x10"), "infinity"
// and "nan".
bool isDecimal(const std::string& text) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < text.size() && isDigit(text[i])) ++i;
    return i - from;
  };
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == text.size();
}

// "nan", "-inf", "Infinity": what strtod would read as a number that is not finite.
bool namesInfinityOrNan(const std::string& text) {
  std::string word = text.substr(text[0] == '+' || text[0] == '-' ? 1 : 0);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word == "nan" || word == "inf" || word == "infinity";
}

}  // namespace

double parseFiniteNumber(const std::string& text) {
  if (!isDecimal(text)) {
    throw UsageError(quoteValue(text) +
                     (namesInfinityOrNan(text) ? " is not a finite number" : " is not a number"));
  }
  errno = 0;
  const double value = std::strtod(text.c_str(), nullptr);
  // strtod also reports ERANGE for underflow (1e-310 is subnormal, 1e-400 becomes 0); only
  // overflow to ±inf is an error.
  if (std::isinf(value) && errno == ERANGE) {
    throw UsageError(quoteValue(text) + " is too large for a double (beyond ±1.8e308)");
  }
  return value;
}

CLI::Validator wholeNumber(long long min, long long max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        const bool negative = !text.empty() && text[0] == '-';
        const bool digitsOnly = text.size() > (negative ? 1u : 0u) &&
                                std::all_of(text.begin() + (negative ? 1 : 0), text.end(), isDigit);
        if (!digitsOnly) return quoteValue(text) + " is not a whole number";
        long long value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error != std::errc() || end != text.data() + text.size() || value < min ||
            value > max) {
          return quoteValue(text) + " is out of range (" + std::to_string(min) + " to " +
                 std::to_string(max) + ")";
        }
        return "";
      },
      "INTEGER");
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
