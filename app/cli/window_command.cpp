#include "cli/window_command.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/errors.hpp"
#include "cli/image_size.hpp"
#include "cli/lesson_chapters.hpp"
#include "cli/numbers.hpp"
#include "cli/output.hpp"
#include "files/atomic_file.hpp"
#include "labs/state_file.hpp"
#include "state/presets.hpp"
#include "window/layout.hpp"
#include "window/run_window.hpp"

namespace gimbal::cli {

namespace {

// --frames: ImGui needs 3 frames to settle; the caps only stop a typo from running for hours.
constexpr int kMinFrames = 3;
constexpr int kMaxFrames = 10000;

struct Options {
  std::optional<std::string> preset;
  std::optional<std::string> stateFile;
  std::optional<float> scale;
  std::optional<int> frames;
  std::optional<std::string> screenshot;
  std::optional<int> benchFrames;
  std::optional<int> width, height;
  std::optional<std::string> screenshotDir;
  bool listPresets = false;
  std::vector<std::string> lessons;
  bool lessonsOnly = false;
};

[[noreturn]] void exitForUsage(const std::string& message) {
  std::cerr << message << std::endl;
  std::exit(kUsageExitCode);
}

// A directory the window will write into: it must exist and be writable now, so that a
// typo is refused before the window opens rather than after the frames are drawn.
void checkWritableDirectory(const std::string& option, const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec) || ::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw UsageError(option + ": cannot write into " + dir.string() +
                     ": not an existing, writable directory");
  }
}

void checkCount(const char* option, const std::optional<int>& value, int min) {
  if (value && (*value < min || *value > kMaxFrames)) {
    throw UsageError(std::string(option) + " must be within " + std::to_string(min) + ".." +
                     std::to_string(kMaxFrames) + ", got " + std::to_string(*value));
  }
}

void runWindowCommand(const Options& opt) {
  if (opt.listPresets) {
    for (const auto& name : presetNames()) print(name + '\n');
    return;
  }
  namespace fs = std::filesystem;
  window::WindowOptions w;
  bool newStateFile = false;
  try {
    if (opt.preset) w.state = labs::stateFromJson(presetJson(*opt.preset), w.state);
    if (opt.stateFile) {
      if (opt.stateFile->empty()) throw UsageError("--state needs a file name");
      // A file that does not exist yet is where Ctrl+S will create it.
      std::error_code ec;
      newStateFile = !fs::exists(fs::symlink_status(*opt.stateFile, ec));
      if (!newStateFile) w.state = labs::loadStateFile(*opt.stateFile, w.state);
    }
  } catch (const StateError& e) {
    throw UsageError(e.what());
  } catch (const PresetError& e) {
    throw UsageError(e.what());
  }
  for (const auto& size : {opt.width, opt.height}) {
    if (size) checkImageSize(*size);
  }
  checkFontScale(opt.scale);
  checkCount("--frames", opt.frames, kMinFrames);
  checkCount("--bench-frames", opt.benchFrames, 1);
  if (opt.frames.has_value() != opt.screenshot.has_value()) {
    throw UsageError("--frames N and --screenshot FILE go together");
  }
  if (opt.frames && opt.benchFrames) {
    throw UsageError("--frames and --bench-frames exclude each other");
  }
  if (opt.screenshot) {
    if (opt.screenshot->empty()) throw UsageError("--screenshot needs a file name");
    std::error_code ec;
    if (fs::is_directory(*opt.screenshot, ec)) {
      throw UsageError("--screenshot: " + *opt.screenshot + " is a directory");
    }
    const fs::path parent = fs::path(*opt.screenshot).parent_path();
    checkWritableDirectory("--screenshot", parent.empty() ? fs::path(".") : parent);
    try {
      checkWritableTarget(*opt.screenshot);
    } catch (const FileError& e) {
      throw UsageError(std::string("--screenshot: ") + e.what());
    }
  }
  if (opt.screenshotDir) {
    if (opt.screenshotDir->empty()) throw UsageError("--screenshot-dir needs a directory");
    checkWritableDirectory("--screenshot-dir", *opt.screenshotDir);
  }
  w.width = opt.width;
  w.height = opt.height;
  w.fontScale = opt.scale;
  w.frames = opt.frames.value_or(0);
  w.screenshot = opt.screenshot.value_or("");
  w.benchFrames = opt.benchFrames.value_or(0);
  w.screenshotDir = opt.screenshotDir.value_or("");
  w.newStateFile = newStateFile;
  if (opt.lessonsOnly && opt.lessons.empty())
    throw UsageError("--lessons-only needs --lessons FILE");
  if (!opt.lessons.empty()) w.lessons = lessonChapters(opt.lessons, opt.lessonsOnly);
  if (opt.stateFile) {
    w.statePath = *opt.stateFile;
  } else if (const std::string dir = window::configDirectory(); !dir.empty()) {
    w.statePath = (fs::path(dir) / "state.json").string();
  }  // else none: Ctrl+S and Ctrl+O say why (window::kNoStateFile)
  if (!window::displayAvailable()) exitForUsage(window::kNoDisplayMessage);
  const int status = window::runWindow(w);
  if (status != 0) std::exit(status);
}

}  // namespace

void addWindowCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "window", "Open the interactive window (the default when no command is given).");
  auto* preset = cmd->add_option("--preset", opt->preset, "start from a preset");
  cmd->add_option("--state", opt->stateFile,
                  "start from a state file (JSON), or name a new one; Ctrl+S saves to it, Ctrl+O "
                  "reloads it")
      ->excludes(preset);
  cmd->add_option("--scale", opt->scale, "font scale for projectors, 0.5..3 (Ctrl +/-)");
  cmd->add_option("--frames", opt->frames,
                  "render N frames (3..10000: ImGui settles in 3), save --screenshot, exit")
      ->check(wholeNumber<int>());
  cmd->add_option("--screenshot", opt->screenshot, "the PNG --frames writes");
  cmd->add_option("--bench-frames", opt->benchFrames,
                  "render N frames (1..10000) unchanged, then N with the sweep playing, and print "
                  "the median, p95 and max frame times")
      ->check(wholeNumber<int>());
  cmd->add_option("--width", opt->width, "window width (default: as last time, or 1600)")
      ->check(wholeNumber<int>());
  cmd->add_option("--height", opt->height, "window height (default: as last time, or 900)")
      ->check(wholeNumber<int>());
  cmd->add_option("--screenshot-dir", opt->screenshotDir,
                  "where F12 saves screenshots (default: the current directory)");
  cmd->add_option("--lessons", opt->lessons,
                  "a lesson file of your own (docs/lessons.md), after the built-in lessons; "
                  "may be given more than once");
  cmd->add_flag("--lessons-only", opt->lessonsOnly, "only the --lessons files' steps");
  cmd->add_flag("--list-presets", opt->listPresets, "list the presets and exit");
  cmd->footer(R"(The window shows the same pixels as `gimbal-lab snapshot` for the same state and
size. F1 lists the keyboard shortcuts. The layout (size, position, font scale, theme,
lessons panel) is remembered in $XDG_CONFIG_HOME/gimbal-lab/layout.json
(~/.config/gimbal-lab/ without XDG_CONFIG_HOME).

EXAMPLES
  gimbal-lab
  gimbal-lab --preset gunner-80
  gimbal-lab window --preset gimbal-zyx-lock --scale 1.5
  gimbal-lab window --lessons my-lessons.toml --lessons-only
  xvfb-run -a gimbal-lab window --preset gunner-80 --frames 5 --screenshot out.png)");
  cmd->callback([opt] { runWindowCommand(*opt); });
  // `gimbal-lab` alone opens the window with its defaults.
  app.callback([&app] {
    if (app.get_subcommands().empty()) runWindowCommand(Options{});
  });
}

}  // namespace gimbal::cli
