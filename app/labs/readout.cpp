#include "labs/readout.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gimbal::labs {

std::optional<ReadoutFormat> parseReadoutFormat(std::string_view spec) {
  ReadoutFormat format;
  format.text = std::string(spec);
  std::size_t i = 0;
  if (i < spec.size() && spec[i] == '+') {
    format.sign = true;
    ++i;
  }
  if (i < spec.size() && spec[i] == '.') {
    ++i;
    const std::size_t digits = i;
    int precision = 0;
    while (i < spec.size() && spec[i] >= '0' && spec[i] <= '9' && i - digits < 2) {
      precision = 10 * precision + (spec[i++] - '0');
    }
    if (i == digits || precision > 12) return std::nullopt;
    format.precision = precision;
  }
  if (i < spec.size()) {
    const char type = spec[i++];
    if (type != 'f' && type != 'e' && type != 'g') return std::nullopt;
    format.type = type;
  } else if (!spec.empty()) {
    return std::nullopt;  // "+" or ".2" alone: say which notation
  }
  if (i != spec.size()) return std::nullopt;
  return format;
}

namespace {

std::string numberWithFormat(double x, const ReadoutFormat& format) {
  if (std::isnan(x)) return "undefined";
  if (std::isinf(x)) return x > 0 ? (format.sign ? "+∞" : "∞") : "−∞";
  const int precision = format.precision >= 0 ? format.precision : 6;
  char spec[16];
  std::snprintf(spec, sizeof spec, "%%%s.%d%c", format.sign ? "+" : "", precision, format.type);
  char text[64];
  std::snprintf(text, sizeof text, spec, x);
  // A value that rounds to zero prints without its sign: "-0.000" is 0 to a reader.
  const std::string printed = text;
  if (printed.find_first_of("123456789") == std::string::npos && std::signbit(x)) {
    std::snprintf(text, sizeof text, spec, 0.0);
  }
  return text;
}

}  // namespace

std::string formatReadout(const ReadoutValue& value, const ReadoutFormat& format) {
  if (const auto* words = std::get_if<std::string>(&value)) {
    if (!format.text.empty()) {
      throw std::invalid_argument("is words, which take no number format");
    }
    return *words;
  }
  if (const double* x = std::get_if<double>(&value)) return numberWithFormat(*x, format);
  const Eigen::MatrixXd& m = std::get<Eigen::MatrixXd>(value);
  if (m.cols() == 1 || m.rows() == 1) {
    std::string text = "(";
    for (Eigen::Index i = 0; i < m.size(); ++i) {
      text += (i ? ", " : "") + numberWithFormat(m(i), format);
    }
    return text + ")";
  }
  std::string text = "[";
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      text += (c ? " " : r ? "; " : "") + numberWithFormat(m(r, c), format);
    }
  }
  return text + "]";
}

bool readoutHolds(const ReadoutValue& value) {
  if (const auto* words = std::get_if<std::string>(&value)) return !words->empty();
  if (const double* x = std::get_if<double>(&value)) return std::isfinite(*x) && *x != 0.0;
  return std::get<Eigen::MatrixXd>(value).size() > 0;
}

const Readout* findReadout(const std::vector<Readout>& readouts, std::string_view name) {
  for (const Readout& r : readouts) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

}  // namespace gimbal::labs
