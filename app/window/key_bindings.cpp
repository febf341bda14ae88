#include "window/key_bindings.hpp"

// Only the key codes: GLFW must not include a GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>

#include "labs/registry.hpp"

namespace gimbal::window {

using ui::Command;

const std::vector<KeyBinding>& keyBindings() {
  static const std::vector<KeyBinding> table = {
      {GLFW_KEY_F1, false, "F1", Command::ToggleHelp, false},
      {GLFW_KEY_ESCAPE, false, "Esc", Command::CloseHelp, false},
      {GLFW_KEY_TAB, false, "Tab", Command::NextLab, false},
      {GLFW_KEY_LEFT, false, "←", Command::NudgeLeft, true},
      {GLFW_KEY_RIGHT, false, "→", Command::NudgeRight, true},
      {GLFW_KEY_UP, false, "↑", Command::NudgeUp, true},
      {GLFW_KEY_DOWN, false, "↓", Command::NudgeDown, true},
      {GLFW_KEY_LEFT_BRACKET, false, "[", Command::NudgeThirdDown, true},
      {GLFW_KEY_RIGHT_BRACKET, false, "]", Command::NudgeThirdUp, true},
      {GLFW_KEY_0, false, "0", Command::Snap0, false},
      {GLFW_KEY_1, false, "1", Command::Snap1, false},
      {GLFW_KEY_2, false, "2", Command::Snap2, false},
      {GLFW_KEY_3, false, "3", Command::Snap3, false},
      {GLFW_KEY_4, false, "4", Command::Snap4, false},
      {GLFW_KEY_R, false, "R", Command::Reset, false},
      {GLFW_KEY_SPACE, false, "Space", Command::TogglePlay, false},
      {GLFW_KEY_F5, false, "F5", Command::CameraAuto, false},
      {GLFW_KEY_F6, false, "F6", Command::CameraCloseUp, false},
      {GLFW_KEY_F7, false, "F7", Command::CameraSide, false},
      {GLFW_KEY_F8, false, "F8", Command::CameraTop, false},
      {GLFW_KEY_L, false, "L", Command::ToggleLessons, false},
      {GLFW_KEY_F9, false, "F9", Command::ToggleSidebarSide, false},
      {GLFW_KEY_N, false, "N", Command::NextStep, false},
      {GLFW_KEY_B, false, "B", Command::PreviousStep, false},
      // What presentation clickers send.
      {GLFW_KEY_PAGE_DOWN, false, "PageDown", Command::NextStep, false},
      {GLFW_KEY_PAGE_UP, false, "PageUp", Command::PreviousStep, false},
      {GLFW_KEY_ENTER, false, "Enter", Command::Reveal, false},
      {GLFW_KEY_KP_ENTER, false, "Enter", Command::Reveal, false},
      {GLFW_KEY_U, false, "U", Command::TogglePanels, false},
      {GLFW_KEY_H, false, "H", Command::ToggleHighContrast, false},
      {GLFW_KEY_F2, false, "F2", Command::KeyboardPanels, false},
      {GLFW_KEY_EQUAL, true, "Ctrl+=", Command::FontLarger, false},
      {GLFW_KEY_KP_ADD, true, "Ctrl+=", Command::FontLarger, false},
      {GLFW_KEY_MINUS, true, "Ctrl+−", Command::FontSmaller, false},
      {GLFW_KEY_KP_SUBTRACT, true, "Ctrl+−", Command::FontSmaller, false},
      {GLFW_KEY_0, true, "Ctrl+0", Command::FontReset, false},
      {GLFW_KEY_F11, false, "F11", Command::ToggleFullscreen, false},
      {GLFW_KEY_S, true, "Ctrl+S", Command::SaveState, false},
      {GLFW_KEY_O, true, "Ctrl+O", Command::LoadState, false},
      {GLFW_KEY_F12, false, "F12", Command::Screenshot, false},
      {GLFW_KEY_R, true, "Ctrl+R", Command::Record, false},
      {GLFW_KEY_L, true, "Ctrl+L", Command::CopyLink, false},
      {GLFW_KEY_Q, true, "Ctrl+Q", Command::Quit, false},
  };
  return table;
}

const KeyBinding* findBinding(int key, bool ctrl) {
  for (const KeyBinding& b : keyBindings()) {
    if (b.key == key && b.ctrl == ctrl) return &b;
  }
  return nullptr;
}

namespace {

std::string nudge(const labs::Parameter* p) {
  return p ? std::string(p->symbol) + ", 1° (Shift: 10°)" : std::string();
}

std::string snaps(const labs::Lab& lab, std::size_t index) {
  const labs::KeyRoles roles = lab.keyRoles();
  if (!roles.vertical || index >= roles.snaps.size()) return {};
  std::string text = std::string("snap ") + roles.vertical->symbol + " to";
  for (std::size_t i = 0; i < roles.snaps.size(); ++i) {
    const double v = roles.snaps[i];
    char value[24];
    std::snprintf(value, sizeof value, "%s %s%g°", i ? "," : "", v < 0 ? "−" : "", std::abs(v));
    text += value;
  }
  return text;
}

std::string camera(const labs::Lab& lab, labs::CameraView view) {
  for (const labs::CameraPreset& preset : lab.cameraPresets()) {
    if (preset.view == view) return std::string("camera: ") + preset.name;
  }
  return {};
}

std::string labTitles() {
  std::string text = "switch scene:";
  for (const auto& lab : labs::registry().all()) {
    text += std::string(text.back() == ':' ? " " : " / ") + lab->title();
  }
  return text;
}

}  // namespace

std::string describe(Command command, const labs::Lab& lab) {
  switch (command) {
    case Command::ToggleHelp:
      return "show or hide this help";
    case Command::CloseHelp:
      return "close this help";
    case Command::NextLab:
      return labTitles();
    case Command::NudgeLeft:
    case Command::NudgeRight:
      return nudge(lab.keyRoles().horizontal);
    case Command::NudgeUp:
    case Command::NudgeDown:
      return nudge(lab.keyRoles().vertical);
    case Command::NudgeThirdDown:
    case Command::NudgeThirdUp:
      return nudge(lab.keyRoles().third);
    case Command::Snap0:
      return snaps(lab, 0);
    case Command::Snap1:
      return snaps(lab, 1);
    case Command::Snap2:
      return snaps(lab, 2);
    case Command::Snap3:
      return snaps(lab, 3);
    case Command::Snap4:
      return snaps(lab, 4);
    case Command::Reset:
      return "reset to the state the window started with";
    case Command::TogglePlay:
      return std::string("play / pause ") + lab.playDescription();
    case Command::CameraAuto:
      return camera(lab, labs::CameraView::Auto);
    case Command::CameraCloseUp:
      return camera(lab, labs::CameraView::CloseUp);
    case Command::CameraSide:
      return camera(lab, labs::CameraView::Side);
    case Command::CameraTop:
      return camera(lab, labs::CameraView::Top);
    case Command::ToggleLessons:
      return "lessons: open at the step for this scene and set it up, or close";
    case Command::ToggleSidebarSide:
      return "move the panels to the other side";
    case Command::NextStep:
      return "next lesson step (after the last: the end of the lessons)";
    case Command::PreviousStep:
      return "previous lesson step";
    case Command::Reveal:
      return "reveal the lesson's answer";
    case Command::TogglePanels:
      return "hide / show the panels";
    case Command::ToggleHighContrast:
      return "high-contrast theme";
    case Command::KeyboardPanels:
      return "the panels by keyboard: ↑ ↓ move between controls, Space presses, ← → move a "
             "slider, Enter types a value; F2 or Esc back to the scene's keys";
    case Command::FontLarger:
      return "larger font";
    case Command::FontSmaller:
      return "smaller font";
    case Command::FontReset:
      return "font scale back to 1";
    case Command::ToggleFullscreen:
      return "fullscreen";
    case Command::SaveState:
      return "save the state file";
    case Command::LoadState:
      return "load the state file";
    case Command::Screenshot:
      return "save a screenshot PNG";
    case Command::Record:
      return "record what Space plays, one cycle, as an animated GIF (again: cancel)";
    case Command::CopyLink:
      return "copy this scene: its state's JSON to the clipboard; in the browser, a link";
    case Command::Quit:
      return "quit";
  }
  return {};
}

std::vector<HelpRow> helpRows(labs::Lab& lab) {
  std::vector<HelpRow> rows;
  for (const KeyBinding& b : keyBindings()) {
    const std::string action = describe(b.command, lab);
    if (action.empty()) continue;
    if (!rows.empty() && rows.back().action == action) {
      // A second key for the same action ("← →"), unless it is the same name again.
      if (rows.back().keys.rfind(b.keyName) == std::string::npos) {
        rows.back().keys += std::string(" ") + b.keyName;
      }
      continue;
    }
    rows.push_back({b.keyName, action});
  }
  for (const labs::LabKey& k : lab.keys()) rows.push_back({k.keys, k.description});
  return rows;
}

const char* firstStartHint(bool touch) {
  return touch ? "drag a finger to orbit  ·  pinch to zoom"
               : "L: lessons  ·  F1: keys  ·  drag to orbit";
}

}  // namespace gimbal::window
