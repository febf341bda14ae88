// The ImGui panels drawn over the scene: the readouts (gunner's mount, or the gimbal's
// matrix, Euler parameters and lock) in the top-left corner and the controls (sliders,
// sequence picker, snap buttons, camera and file buttons) in the top-right corner. Plain
// ImGui calls, run between NewFrame and Render (e.g. by render::Overlay); every number
// comes from core/. The window and `snapshot` draw the same panels, so their pixels agree.
#pragma once

#include <imgui.h>

#include <map>
#include <string>
#include <vector>

#include "state.hpp"

namespace gimbal::ui {

// What a button in the controls asks the window to do; the state itself is edited in place.
enum class Action {
  Reset,
  TogglePlay,
  CameraAuto,
  CameraBarrel,
  CameraSide,
  CameraTop,
  ToggleLessons,
  ToggleHelp,
  SaveState,
  LoadState,
  Screenshot,
};

// Screen rectangles of named controls, for tests that send real mouse events to them.
using WidgetRects = std::map<std::string, ImVec4>;  // name → (x, y, width, height)

struct PanelOptions {
  bool playing = false;                // the sweep animation runs: the button says "Pause"
  bool highContrast = false;           // opaque panels
  WidgetRects* widgetRects = nullptr;  // filled when not null
};

struct PanelResult {
  bool changed = false;  // a control edited the state
  std::vector<Action> actions;
};

// Readouts and controls for `state`, editable by the mouse and keyboard ImGui receives.
PanelResult editPanels(AppState& state, ImFont* bigFont, const PanelOptions& options = {});

// The same panels for a state that cannot change (snapshots): draws editPanels on a copy,
// so a snapshot shows exactly what the window shows for that state.
void drawPanels(const AppState& state, ImFont* bigFont = nullptr);

void drawGunnerPanel(const AppState& state, ImFont* bigFont, bool highContrast);
void drawGimbalPanel(const AppState& state, ImFont* bigFont, bool highContrast);

// The size unit of the panels: 1 at the 20 px body font, larger when the font is scaled.
float uiUnit();

}  // namespace gimbal::ui
