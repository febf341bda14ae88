#include "window/layout.hpp"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "files/atomic_file.hpp"
#include "state/json_fields.hpp"
#include "text/number_text.hpp"

namespace gimbal::window {

using json = nlohmann::json;
using namespace json_fields;

namespace {

int readInt(const json& object, const char* key, int min, int max) {
  const json& v = object[key];
  // Non-negative integers are stored unsigned: compare each kind in its own type.
  const bool inRange =
      v.is_number_unsigned()
          ? (min <= 0 || v.get<std::uint64_t>() >= static_cast<std::uint64_t>(min)) &&
                v.get<std::uint64_t>() <= static_cast<std::uint64_t>(max)
          : v.is_number_integer() && v.get<std::int64_t>() >= min && v.get<std::int64_t>() <= max;
  if (!inRange) {
    throw StateError(std::string("window.") + key + " must be an integer within [" +
                     std::to_string(min) + ", " + std::to_string(max) + "], got " +
                     json_fields::describe(v));
  }
  return static_cast<int>(v.get<std::int64_t>());
}

}  // namespace

std::string configDirectory() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  if (xdg && *xdg) return (std::filesystem::path(xdg) / "gimbal-lab").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (std::filesystem::path(home) / ".config" / "gimbal-lab").string();
  return {};
}

Layout parseLayout(const std::string& text) {
  Layout layout;
  const json doc = json_fields::parse(text);
  checkKeys(doc, "the layout", {"window", "fontScale", "highContrast", "lessons", "sidebar"});
  if (doc.contains("window")) {
    const json& w = doc["window"];
    checkKeys(w, "\"window\"", {"x", "y", "width", "height"});
    if (w.contains("x") != w.contains("y")) throw StateError("window.x and window.y go together");
    if (w.contains("x")) {
      layout.x = readInt(w, "x", -kMaxLayoutPosition, kMaxLayoutPosition);
      layout.y = readInt(w, "y", -kMaxLayoutPosition, kMaxLayoutPosition);
    }
    if (w.contains("width")) layout.width = readInt(w, "width", kMinLayoutSize, kMaxLayoutSize);
    if (w.contains("height")) layout.height = readInt(w, "height", kMinLayoutSize, kMaxLayoutSize);
  }
  double fontScale = layout.fontScale;
  readIfPresent(doc, "fontScale", "the layout", fontScale);
  if (!(fontScale >= kMinFontScale && fontScale <= kMaxFontScale)) {
    throw StateError("fontScale must be within [" + numberText(kMinFontScale) + ", " +
                     numberText(kMaxFontScale) + "], got " + numberText(fontScale));
  }
  layout.fontScale = static_cast<float>(fontScale);
  readIfPresent(doc, "highContrast", "the layout", layout.highContrast);
  readIfPresent(doc, "lessons", "the layout", layout.lessonsOpen);
  if (doc.contains("sidebar")) {
    const json& side = doc["sidebar"];
    if (side != "left" && side != "right") {
      throw StateError("sidebar must be \"left\" or \"right\", got " + json_fields::describe(side));
    }
    layout.sidebarRight = side == "right";
  }
  return layout;
}

Layout loadLayout(const std::string& path, std::string& warning) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(std::filesystem::symlink_status(path, ec))) {
    return Layout{};
  }
  try {
    return parseLayout(readFile(path, kMaxFileBytes));
  } catch (const std::exception& e) {
    warning = "ignoring the layout file " + path + ": " + e.what();
    return Layout{};
  }
}

std::string layoutToJson(const Layout& layout) {
  json w = {{"width", layout.width}, {"height", layout.height}};
  if (layout.x && layout.y) {
    w["x"] = *layout.x;
    w["y"] = *layout.y;
  }
  const json doc = {{"window", w},
                    {"fontScale", layout.fontScale},
                    {"highContrast", layout.highContrast},
                    {"lessons", layout.lessonsOpen},
                    {"sidebar", layout.sidebarRight ? "right" : "left"}};
  return doc.dump(2) + "\n";
}

void saveLayout(const std::string& path, const Layout& layout) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  if (ec)
    throw FileError("cannot create " + std::filesystem::path(path).parent_path().string() + ": " +
                    ec.message());
  writeFileAtomically(path, layoutToJson(layout));
}

}  // namespace gimbal::window
