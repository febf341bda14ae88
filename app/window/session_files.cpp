#include "window/session_files.hpp"

#include <filesystem>

#include "files/atomic_file.hpp"
#include "labs/state_file.hpp"
#include "render/image.hpp"

namespace gimbal::window {

SessionFiles::SessionFiles(std::string statePath, std::string screenshotDir)
    : statePath_(std::move(statePath)), screenshotDir_(std::move(screenshotDir)) {}

std::string SessionFiles::saveState(const AppState& state) const {
  if (statePath_.empty()) return std::string("could not save the state: ") + kNoStateFile;
  try {
    labs::validateState(state);  // what is written must read back
    const std::filesystem::path parent = std::filesystem::path(statePath_).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    labs::saveStateFile(statePath_, state);
    return "saved the state to " + statePath_;
  } catch (const std::exception& e) {
    return std::string("could not save the state: ") + e.what();
  }
}

std::optional<AppState> SessionFiles::loadState(const AppState& current,
                                                std::string& message) const {
  if (statePath_.empty()) {
    message = std::string("could not load the state: ") + kNoStateFile;
    return std::nullopt;
  }
  try {
    // labs::loadStateFile applies the file on a copy and validates it, so a bad file changes
    // nothing.
    AppState loaded = labs::loadStateFile(statePath_, current);
    message = "loaded the state from " + statePath_;
    return loaded;
  } catch (const std::exception& e) {
    message = std::string("could not load the state: ") + e.what() + "; kept the current state";
    return std::nullopt;
  }
}

std::string SessionFiles::freshPath(const char* extension) const {
  const std::string name = screenshotName(extension);
  const std::filesystem::path dir = screenshotDir_.empty() ? std::filesystem::current_path()
                                                           : std::filesystem::path(screenshotDir_);
  std::filesystem::path path = dir / name;
  for (int i = 2; std::filesystem::exists(path); ++i) {  // two in one second
    path = dir / (name.substr(0, name.size() - 4) + "-" + std::to_string(i) + extension);
  }
  return std::filesystem::absolute(path).string();
}

std::string SessionFiles::saveAnimation(const std::string& gif) const {
  const std::string path = freshPath(".gif");
  try {
    writeFileAtomically(path, gif);
  } catch (const FileError& e) {
    return std::string("could not save the animation: ") + e.what();
  }
  return "saved the animation to " + path;
}

std::string SessionFiles::saveScreenshot(const render::Image& image) const {
  if (image.width == 0) return "could not save the screenshot: nothing drawn yet";
  const std::string absolute = freshPath(".png");
  std::string error;
  if (!render::writePng(image, absolute, error)) return "could not save the screenshot: " + error;
  return "saved the screenshot to " + absolute;
}

}  // namespace gimbal::window
