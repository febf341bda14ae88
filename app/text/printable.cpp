#include "text/printable.hpp"

#include <cstdio>

namespace gimbal {
namespace {

// The length of the UTF-8 sequence at text[i], or 1 for a byte that does not start a
// whole one (such a byte is kept as it is: it cannot break a line).
std::size_t sequenceLength(std::string_view text, std::size_t i) {
  const auto lead = static_cast<unsigned char>(text[i]);
  const std::size_t length = lead >= 0xF8   ? 1
                             : lead >= 0xF0 ? 4
                             : lead >= 0xE0 ? 3
                             : lead >= 0xC0 ? 2
                                            : 1;
  if (i + length > text.size()) return 1;
  for (std::size_t k = 1; k < length; ++k) {
    if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) return 1;
  }
  return length;
}

std::string hexEscape(const char* format, unsigned value) {
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// The escape for the character at text[i] (of `length` bytes), or "" if it is printed as
// it is.
std::string escapeOf(std::string_view text, std::size_t i, std::size_t length) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[i + k]); };
  if (length == 1) {
    switch (text[i]) {
      case '\n':
        return "\\n";
      case '\r':
        return "\\r";
      case '\t':
        return "\\t";
      default:
        break;
    }
    // A byte of 0x80 and above alone starts no whole UTF-8 sequence: shown by its value, so
    // that no terminal or browser guesses what it means.
    return byte(0) < 0x20 || byte(0) >= 0x7F ? hexEscape("\\x%02x", byte(0)) : "";
  }
  if (length == 2 && byte(0) == 0xC2 && byte(1) >= 0x80 && byte(1) <= 0x9F) {
    return hexEscape("\\u%04x", byte(1));  // C1 controls U+0080..U+009F, NEL among them
  }
  if (length == 3 && byte(0) == 0xE2 && byte(1) == 0x80 && (byte(2) == 0xA8 || byte(2) == 0xA9)) {
    return hexEscape("\\u%04x", 0x2000u + (byte(2) - 0x80u));  // U+2028, U+2029
  }
  return "";
}

}  // namespace

std::string printable(std::string_view text, std::size_t maxBytes) {
  constexpr std::string_view kCut = "...";
  std::string out;
  std::size_t fits = 0;  // the length of `out` after the last character that leaves room for kCut
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = sequenceLength(text, i);
    const std::string escape = escapeOf(text, i, length);
    if (escape.empty()) {
      out.append(text.substr(i, length));
    } else {
      out += escape;
    }
    if (out.size() + kCut.size() <= maxBytes) fits = out.size();
    if (out.size() > maxBytes) break;
    i += length;
  }
  if (out.size() <= maxBytes) return out;
  out.resize(fits);
  return out += kCut;
}

std::string quoteValue(std::string_view text) {
  const std::string shown = printable(text, kQuotedValueBytes);
  const bool cut = printable(text, text.size() * 4 + 3) != shown;  // an escape is ≤ 4 bytes
  return "'" + shown + "'" + (cut ? " (cut from " + std::to_string(text.size()) + " bytes)" : "");
}

}  // namespace gimbal
