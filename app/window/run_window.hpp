// The interactive window: a GLFW window showing the same frame as `snapshot` (scene +
// panels rendered into the app's Framebuffer, then blitted), with mouse and keyboard
// control, lessons, the try-to-aim exercise, and headless-friendly modes for CI.
#pragma once

#include <optional>
#include <string>

#include "labs/lesson_file.hpp"
#include "state/state.hpp"

namespace gimbal::window {

struct WindowOptions {
  AppState state;                    // the starting state (also what Reset returns to)
  std::string statePath;             // where Ctrl+S saves and Ctrl+O loads; empty: nowhere
  bool newStateFile = false;         // statePath does not exist yet: Ctrl+S creates it
  std::optional<int> width, height;  // unset: the remembered layout, or 1600×900
  std::optional<float> fontScale;    // unset: the remembered layout, or 1
  bool touch = false;  // a touch screen (the browser's coarse pointer): hints name gestures
  int frames = 0;      // > 0: render this many frames, save `screenshot`, exit
  std::string screenshot;
  int benchFrames = 0;        // > 0: render this many frames and print frame times
  std::string screenshotDir;  // where F12 writes; empty: the current directory
  std::vector<labs::LessonChapter> lessons = labs::builtinLessons();  // the lessons panel's
};

// The message printed, exactly, when there is no display to open a window on.
inline constexpr const char* kNoDisplayMessage =
    "no display found (DISPLAY/WAYLAND_DISPLAY unset); use 'gimbal-lab snapshot' or run "
    "under xvfb-run";

bool displayAvailable();

// Runs the window until it is closed (or the frames/bench run ends). Returns the process
// exit status: 0, or 1 with a message on stderr if the window or GL cannot be set up.
int runWindow(const WindowOptions& options);

}  // namespace gimbal::window
