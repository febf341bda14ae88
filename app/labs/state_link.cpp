#include "labs/state_link.hpp"

#include <cstdint>
#include <string_view>

#include "labs/state_file.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_";
constexpr std::string_view kPresetKey = "preset=";
constexpr std::string_view kStateKey = "state=";

int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '-') return 62;
  if (c == '_') return 63;
  return -1;
}

bool startsWith(const std::string& text, std::string_view prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::string encodeBase64Url(const std::string& bytes) {
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (unsigned char byte : bytes) {
    bits = (bits << 8) | byte;
    count += 8;
    while (count >= 6) {
      count -= 6;
      out += kAlphabet[(bits >> count) & 63];
    }
  }
  if (count > 0) out += kAlphabet[(bits << (6 - count)) & 63];
  return out;
}

std::optional<std::string> decodeBase64Url(const std::string& text) {
  if (text.size() % 4 == 1) return std::nullopt;  // no byte count leaves one character over
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    const int value = sextet(c);
    if (value < 0) return std::nullopt;
    bits = (bits << 6) | static_cast<std::uint32_t>(value);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xFF);
    }
  }
  return out;
}

std::string stateFragment(const AppState& state) {
  // Without the state file's indentation the link is about a third shorter.
  return std::string(kStateKey) + encodeBase64Url(stateToJson(state, kOneLine));
}

FragmentParts splitFragment(const std::string& fragment) {
  const std::string text = !fragment.empty() && fragment[0] == '#' ? fragment.substr(1) : fragment;
  constexpr std::string_view kLessonsKey = "lessons=";
  FragmentParts parts;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('&', start), text.size());
    const std::string part = text.substr(start, end - start);
    if (startsWith(part, kLessonsKey)) {
      parts.lessons = part.substr(kLessonsKey.size());
    } else if (!part.empty()) {
      // What is not the lessons' is the scene's, checked by stateFromFragment.
      parts.scene += (parts.scene.empty() ? "" : "&") + part;
    }
    start = end + 1;
  }
  return parts;
}

std::optional<AppState> stateFromFragment(const std::string& fragment, const AppState& base) {
  const std::string text = !fragment.empty() && fragment[0] == '#' ? fragment.substr(1) : fragment;
  if (text.empty()) return std::nullopt;
  std::string json;
  if (startsWith(text, kPresetKey)) {
    json = presetJson(text.substr(kPresetKey.size()));
  } else if (startsWith(text, kStateKey)) {
    const std::optional<std::string> decoded = decodeBase64Url(text.substr(kStateKey.size()));
    if (!decoded) throw StateError("the link's state is not URL-safe base64");
    json = *decoded;
  } else {
    throw StateError("the link asks for neither #preset=NAME nor #state=...");
  }
  return stateFromJson(json, base);  // which validates it
}

}  // namespace gimbal::labs
