// The keyboard shortcuts of the window, and the F1 overlay that lists them.
#pragma once

#include <vector>

namespace gimbal::ui {

struct Shortcut {
  const char* keys;
  const char* action;
};

// In the order the help overlay lists them; the window's key handler implements each.
const std::vector<Shortcut>& shortcuts();

// A centred window listing shortcuts() and the mouse controls; `open` is cleared when the
// user closes it.
void drawHelpOverlay(bool& open);

}  // namespace gimbal::ui
