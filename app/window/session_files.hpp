// The files a window session reads and writes besides its layout: the state file (Ctrl+S
// and Ctrl+O) and the F12 screenshots. Each operation returns the message the user sees.
// The desktop's are files (session_files.cpp); the browser's are downloads and the file
// picker (web/session_files_web.cpp).
#pragma once

#include <ctime>
#include <optional>
#include <string>

#include "render/image.hpp"
#include "state/state.hpp"

namespace gimbal::window {

// Why there is no state file when the window was started without --state and neither
// XDG_CONFIG_HOME nor HOME says where the configuration goes.
inline constexpr const char* kNoStateFile =
    "no state file: XDG_CONFIG_HOME and HOME are both unset; start with --state FILE";

// A screenshot's or an animation's name for now: gimbal-lab-YYYYMMDD-HHMMSS.png (or .gif).
inline std::string screenshotName(const char* extension = ".png") {
  char name[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(name, sizeof name, "gimbal-lab-%Y%m%d-%H%M%S", std::localtime(&now));
  return name + std::string(extension);
}

class SessionFiles {
 public:
  // An empty `statePath`: there is none (kNoStateFile), and save and load say so.
  SessionFiles(std::string statePath, std::string screenshotDir);

  // Validates the state, then saves it atomically, creating the directory; returns
  // "saved ..." or why it could not.
  std::string saveState(const AppState& state) const;
  // The file applied on top of `current`, or none with `message` saying why (the
  // current state is then kept; loading never writes). In the browser: always none, and
  // the file picker opens (WindowApp::loadStateText takes the file).
  std::optional<AppState> loadState(const AppState& current, std::string& message) const;
  // Saves the image as gimbal-lab-YYYYMMDD-HHMMSS.png, with -2, -3, ... for more in the
  // same second, in the screenshot directory (the current one by default).
  std::string saveScreenshot(const render::Image& image) const;
  // Saves an animated GIF's bytes as gimbal-lab-YYYYMMDD-HHMMSS.gif beside the screenshots
  // (in the browser: a download).
  std::string saveAnimation(const std::string& gif) const;

  const std::string& statePath() const { return statePath_; }

 private:
  // A new file's path in the screenshot directory, named for now (screenshotName).
  std::string freshPath(const char* extension) const;

  std::string statePath_;
  std::string screenshotDir_;
};

}  // namespace gimbal::window
