// The window's keys: one table that the key handler and the F1 help both read, so the
// help can only list keys that work. Each lab adds its own letter keys (Lab::keys), and
// says what the generic keys (arrows, digits, camera) mean in it.
#pragma once

#include <string>
#include <vector>

#include "labs/lab.hpp"
#include "ui/command.hpp"

namespace gimbal::window {

struct KeyBinding {
  int key;              // GLFW key code
  bool ctrl;            // Ctrl must be held (Shift is free: it makes nudges 10°)
  const char* keyName;  // as the help and the README write it
  ui::Command command;
  bool repeats;  // acts again while held
};

const std::vector<KeyBinding>& keyBindings();

// The binding of a key press, or null.
const KeyBinding* findBinding(int key, bool ctrl);

// What a command does in `lab`, as the help says it; empty if it does nothing there.
std::string describe(ui::Command command, const labs::Lab& lab);

// The help's rows for `lab`: the generic keys that act in it (neighbours with the same
// action share a row, "← →"), then the lab's own keys.
struct HelpRow {
  std::string keys;
  std::string action;
};
std::vector<HelpRow> helpRows(labs::Lab& lab);

// The hint shown at the first start until the first input: the keys to begin with, or on a
// touch screen, which has none, the gestures (the lessons and help are buttons in sight).
const char* firstStartHint(bool touch);

}  // namespace gimbal::window
