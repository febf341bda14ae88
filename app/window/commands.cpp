// The window's commands, from the key table, the lab's own keys and the panels' buttons.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "labs/panels.hpp"
#include "labs/state_file.hpp"
#include "text/printable.hpp"
#include "window/key_bindings.hpp"
#include "window/window_app.hpp"

namespace gimbal::window {

using ui::Command;

void WindowApp::onKey(int key, int action, int mods) {
  wake();
  showHint_ = false;
  noteTap(key, action);
  if (action == GLFW_RELEASE || ImGui::GetIO().WantTextInput) return;
  const bool ctrl = mods & GLFW_MOD_CONTROL;
  const bool shift = mods & GLFW_MOD_SHIFT;
  const bool repeat = action == GLFW_REPEAT;
  // With the panels by keyboard, ImGui's navigation has the keys (its callback follows this
  // one), but for the Ctrl and function keys, which it does not use, and the two that end it.
  const bool functionKey = key >= GLFW_KEY_F1 && key <= GLFW_KEY_F25;
  if (panelsByKeyboard_ && ((!ctrl && !functionKey) || key == GLFW_KEY_F2)) {
    if (key == GLFW_KEY_ESCAPE || key == GLFW_KEY_F2) {
      if (!repeat) perform(Command::KeyboardPanels);
    }
    return;
  }
  if (!ctrl) {
    for (labs::LabKey& k : lab().keys()) {
      if (k.key == key && k.shift == shift) {
        if (!repeat || k.repeats) k.apply(state_);
        return;
      }
    }
  }
  const KeyBinding* binding = findBinding(key, ctrl);
  if (binding && (!repeat || binding->repeats)) {
    perform(binding->command, shift);
  } else if (!binding && !ctrl && !repeat) {
    sayWhoseKey(key, shift);
  }
}

// ImGui 1.86 reads io.KeysDown once per frame, so a key pressed and released between two
// frames (a quick tap of Enter, or xdotool's) never reaches it: a Ctrl+click entry then
// stays in edit mode and takes every later key. A tap is kept down for one frame instead.
// (GLFW calls this before ImGui's own callback, which then clears the key on release.)
void WindowApp::noteTap(int key, int action) {
  if (key < 0 || key >= static_cast<int>(IM_ARRAYSIZE(ImGui::GetIO().KeysDown))) return;
  if (action == GLFW_PRESS) {
    pressedSinceFrame_.push_back(key);
  } else if (action == GLFW_RELEASE &&
             std::find(pressedSinceFrame_.begin(), pressedSinceFrame_.end(), key) !=
                 pressedSinceFrame_.end()) {
    tapped_.push_back(key);
  }
}

void WindowApp::replayTaps() {
  ImGuiIO& io = ImGui::GetIO();
  for (int key : heldForTap_) {
    // The last frame saw it down; up now, unless it has been pressed again since.
    if (std::find(pressedSinceFrame_.begin(), pressedSinceFrame_.end(), key) ==
        pressedSinceFrame_.end()) {
      io.KeysDown[key] = false;
    }
  }
  heldForTap_ = std::move(tapped_);
  tapped_.clear();
  for (int key : heldForTap_) io.KeysDown[key] = true;
  pressedSinceFrame_.clear();
}

// A key of other labs does nothing here; it says whose it is rather than nothing.
void WindowApp::sayWhoseKey(int key, bool shift) {
  std::string owners;
  for (const auto& other : labs_.all()) {
    for (const labs::LabKey& k : other->keys()) {
      if (k.key == key && k.shift == shift) {
        owners += std::string(owners.empty() ? "" : "; ") + k.keys + " belongs to the " +
                  other->title() + " (" + k.description + ")";
      }
    }
  }
  if (!owners.empty()) status(owners + "; Tab switches scene");
}

void WindowApp::nudge(const labs::Parameter* parameter, double degrees) {
  // While a lab's exercise runs, the arrows steer it instead (stepAnimation reads them).
  if (!parameter || lab().capturesInput()) return;
  double& value = parameter->field(state_);
  value = std::clamp(value + degrees, parameter->min, parameter->max);
}

void WindowApp::perform(Command command, bool shift) {
  wake();
  const double step = shift ? 10.0 : 1.0;
  const labs::KeyRoles roles = lab().keyRoles();
  const auto snap = [&](std::size_t i) {
    if (roles.vertical && i < roles.snaps.size()) roles.vertical->field(state_) = roles.snaps[i];
  };
  switch (command) {
    case Command::ToggleHelp:
      showHelp_ = !showHelp_;
      break;
    case Command::CloseHelp:
      showHelp_ = false;
      break;
    case Command::NextLab:
      stopLabs();
      state_.lab = labs_.after(state_.lab);
      if (cameraView_) setCameraView(labs::CameraView::Auto);
      break;
    case Command::NudgeLeft:
      nudge(roles.horizontal, -step);
      break;
    case Command::NudgeRight:
      nudge(roles.horizontal, step);
      break;
    case Command::NudgeUp:
      nudge(roles.vertical, step);
      break;
    case Command::NudgeDown:
      nudge(roles.vertical, -step);
      break;
    case Command::NudgeThirdDown:
      nudge(roles.third, -step);
      break;
    case Command::NudgeThirdUp:
      nudge(roles.third, step);
      break;
    case Command::Snap0:
      snap(0);
      break;
    case Command::Snap1:
      snap(1);
      break;
    case Command::Snap2:
      snap(2);
      break;
    case Command::Snap3:
      snap(3);
      break;
    case Command::Snap4:
      snap(4);
      break;
    case Command::Reset:
      state_ = initial_;
      stopLabs();
      cameraView_ = state_.camera ? std::nullopt : std::optional(labs::CameraView::Auto);
      break;
    case Command::TogglePlay:
      lab().setPlaying(state_, !lab().playing());
      break;
    case Command::CameraAuto:
      setCameraView(labs::CameraView::Auto);
      break;
    case Command::CameraCloseUp:
      setCameraView(labs::CameraView::CloseUp);
      break;
    case Command::CameraSide:
      setCameraView(labs::CameraView::Side);
      break;
    case Command::CameraTop:
      setCameraView(labs::CameraView::Top);
      break;
    case Command::ToggleLessons:
      // Shown but not yet started (as the saved layout may leave it): start, not close.
      showLessons_ = !showLessons_ || !lessons_.active();
      if (showLessons_) {
        lessons_.open(state_);
      } else {
        lessons_.close();
      }
      break;
    case Command::ToggleSidebarSide:
      sidebarRight_ = !sidebarRight_;
      break;
    case Command::NextStep:
      showLessons_ = true;
      lessons_.next(state_);
      break;
    case Command::PreviousStep:
      showLessons_ = true;
      lessons_.previous(state_);
      break;
    case Command::Reveal:
      lessons_.reveal();
      break;
    case Command::TogglePanels:
      state_.showPanels = !state_.showPanels;
      break;
    case Command::ToggleHighContrast:
      highContrast_ = !highContrast_;
      rebuildOverlay_ = true;
      break;
    case Command::KeyboardPanels:
      panelsByKeyboard_ = !panelsByKeyboard_;
      focusPanels_ = true;
      status(panelsByKeyboard_ ? "panels by keyboard: ↑ ↓ move, Space presses, ← → move a "
                                 "slider; F2 or Esc: the scene's keys again"
                               : "the scene's keys again");
      break;
    case Command::FontLarger:
      changeFontScale(fontScale_ * 1.25f);
      break;
    case Command::FontSmaller:
      changeFontScale(fontScale_ / 1.25f);
      break;
    case Command::FontReset:
      changeFontScale(1.0f);
      break;
    case Command::ToggleFullscreen:
      toggleFullscreen();
      break;
    case Command::SaveState:
      keepValid();  // the events before this one in the same batch may not have been drawn
      status(files_.saveState(state_));
      break;
    case Command::LoadState:
      loadState();
      break;
    case Command::Screenshot:
      screenshotRequested_ = true;
      break;
    case Command::Record:
      toggleRecording();
      break;
    case Command::CopyLink:
      copyLink();
      break;
    case Command::Quit:
      glfwSetWindowShouldClose(window_->handle(), GLFW_TRUE);
      break;
  }
}

void WindowApp::stopLabs() {
  for (const auto& each : labs_.all()) each->stop();
}

void WindowApp::setCameraView(labs::CameraView view) {
  const std::vector<labs::CameraPreset> presets = lab().cameraPresets();
  const bool offered = std::any_of(presets.begin(), presets.end(),
                                   [view](const labs::CameraPreset& p) { return p.view == view; });
  if (!offered) return;
  cameraView_ = view;
  if (view == labs::CameraView::Auto) {
    state_.camera.reset();
  } else {
    state_.camera = lab().presetCamera(view, state_, frame_.scene.aspect());
  }
}

// The camera the mouse moves: the automatic camera becomes a free one where it stands.
scene::Camera& WindowApp::freeCamera() {
  if (!state_.camera) state_.camera = lab().autoCamera(state_, frame_.scene.aspect());
  cameraView_.reset();
  return *state_.camera;
}

void WindowApp::changeFontScale(float scale) {
  const float clamped = std::clamp(scale, kMinFontScale, kMaxFontScale);
  if (clamped == fontScale_) return;
  fontScale_ = clamped;
  rebuildOverlay_ = true;  // not now: we may be inside ImGui's input callback
  char text[64];
  std::snprintf(text, sizeof text, "font scale %.2f", fontScale_);
  status(text);
}

void WindowApp::toggleFullscreen() {
  GLFWwindow* w = window_->handle();
  if (!fullscreen_) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    const GLFWvidmode* mode = monitor ? glfwGetVideoMode(monitor) : nullptr;
    if (!mode) return;
    glfwGetWindowPos(w, &windowedX_, &windowedY_);
    glfwGetWindowSize(w, &windowedW_, &windowedH_);
    glfwSetWindowMonitor(w, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(w, nullptr, windowedX_, windowedY_, windowedW_, windowedH_, 0);
  }
  fullscreen_ = !fullscreen_;
}

void WindowApp::loadState() {
  std::string message;
  if (std::optional<AppState> loaded = files_.loadState(state_, message)) {
    adopt(*loaded, message);
  } else {
    status(message);
  }
}

void WindowApp::loadStateText(const std::string& name, const std::string& text) {
  try {
    adopt(labs::stateFromJson(text, state_), "loaded the state from " + name);
  } catch (const std::exception& e) {
    status("could not load the state from " + name + ": " + e.what() + "; kept the current state");
  }
}

void WindowApp::loadLessonsText(const std::string& name, const std::string& text) {
  try {
    labs::Labs checking;  // checking sets each step up, which is not for the labs shown
    labs::LessonChapter chapter = labs::readLessonText(text, name, checking);
    const int first = lessons_.stepCount();
    const std::size_t added = chapter.steps.size();
    lessons_.append(std::move(chapter));
    showLessons_ = true;
    lessons_.go(first, state_);
    status("added " + std::to_string(added) + (added == 1 ? " lesson step" : " lesson steps") +
           " from " + name);
  } catch (const labs::LessonFileError& e) {
    const std::string errors = e.what();
    const std::size_t count = 1 + std::count(errors.begin(), errors.end(), '\n');
    status("could not load the lessons from " + name + ": " + errors.substr(0, errors.find('\n')) +
           (count > 1 ? " (and " + std::to_string(count - 1) + " more)" : ""));
  }
}

void WindowApp::adopt(const AppState& loaded, const std::string& message) {
  state_ = loaded;
  stopLabs();
  cameraView_ = state_.camera ? std::nullopt : std::optional(labs::CameraView::Auto);
  status(message);
}

void WindowApp::copyLink() {
  keepValid();
  status(host_.shareState(state_, *window_));
}

// Messages go to stdout and, for a few seconds, into the scene (so they are seen in
// fullscreen too); the title stays "Gimbal Lab".
void WindowApp::status(const std::string& message) {
  const std::string line = printable(message);
  std::cout << line << std::endl;
  toast_ = line;
  toastUntil_ = glfwGetTime() + kToastSeconds;
  wake();
  host_.publishStatus(line);
}

}  // namespace gimbal::window
