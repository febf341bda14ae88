// The browser's session files (window/session_files.hpp): save and screenshot are
// downloads, load is the file picker. The page has no file system of the user's to name.
#include "labs/state_file.hpp"
#include "web/browser.hpp"
#include "window/session_files.hpp"

namespace gimbal::window {

namespace {
constexpr const char* kStateDownload = "gimbal-lab-state.json";
}  // namespace

SessionFiles::SessionFiles(std::string statePath, std::string screenshotDir)
    : statePath_(std::move(statePath)), screenshotDir_(std::move(screenshotDir)) {}

std::string SessionFiles::saveState(const AppState& state) const {
  try {
    labs::validateState(state);  // what is downloaded must load back
    web::downloadText(kStateDownload, labs::stateToJson(state));
    return std::string("downloaded the state as ") + kStateDownload;
  } catch (const std::exception& e) {
    return std::string("could not save the state: ") + e.what();
  }
}

std::optional<AppState> SessionFiles::loadState(const AppState&, std::string& message) const {
  web::chooseStateFile();
  message = "choose a state file to load";
  return std::nullopt;
}

std::string SessionFiles::saveScreenshot(const render::Image& image) const {
  if (image.width == 0) return "could not save the screenshot: nothing drawn yet";
  const std::string name = screenshotName();
  web::downloadPng(name, image);
  return "downloaded the screenshot as " + name;
}

std::string SessionFiles::saveAnimation(const std::string& gif) const {
  const std::string name = screenshotName(".gif");
  web::downloadBytes(name, gif, "image/gif");
  return "downloaded the animation as " + name;
}

}  // namespace gimbal::window
