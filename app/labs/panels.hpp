// The panels of a frame, the same in the window and in `snapshot`: one sidebar, on the left
// or the right, holding the lab's readout, the lessons (in the window, when open) and the
// Controls (scene picker, the lab's own controls, and the buttons for reset, play, camera,
// lessons, help and files), each a section that can be collapsed. The scene is drawn in
// the viewport beside it, so no panel ever covers the subject. Every number comes from the
// lab's view of the state.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "labs/registry.hpp"
#include "scene/camera.hpp"
#include "ui/command.hpp"
#include "ui/widgets.hpp"

namespace gimbal::labs {

// Where the sidebar and the scene go in a width × height framebuffer (pixels, which are
// ImGui's coordinates here). `unit` is the panels' size unit (ui::uiUnit()). Landscape: the
// sidebar beside the scene, on the left or the right. Portrait (taller than wide, a phone or
// a tablet held upright): the scene on top and the panels below it across the width, as a
// sheet `sheetShare` of the height tall (within kMinSheetShare..kMaxSheetShare) with a
// handle above it that drags it taller or shorter.
inline constexpr float kDefaultSheetShare = 0.45f;
inline constexpr float kMinSheetShare = 0.2f, kMaxSheetShare = 0.8f;
// The ImGui window the sidebar (or the sheet) is, by name: the keyboard's focus goes to it.
inline constexpr const char* kPanelsWindow = "Gimbal Lab panels";
struct FrameLayout {
  scene::Viewport scene;   // the whole framebuffer when there is no sidebar
  bool sidebar = false;    // the panels are shown
  ImVec2 sidebarPosition;  // top-left corner
  ImVec2 sidebarSize;
  bool sheet = false;        // portrait: the panels are a sheet below the scene
  float sheetHandle = 0.0f;  // the handle's height, above sidebarPosition
};
FrameLayout frameLayout(int width, int height, float unit, bool panels, bool sidebarRight,
                        float sheetShare = kDefaultSheetShare);

struct PanelOptions {
  bool playing = false;  // the lab plays: the button says "pause"
  bool highContrast = false;
  ui::WidgetRects* widgetRects = nullptr;  // filled when not null
  bool copyLink = false;                   // a "copy link" button (the browser's page)
  // The lessons' section, drawn between the readout and the Controls when not null; it
  // returns whether it changed the state, and clears `open` when the user closes it.
  std::function<bool(bool& open)> lessons;
  bool* lessonsOpen = nullptr;
  // A recording in progress: how far (0..1) and what it does now; the button cancels it.
  std::optional<float> recording;
  std::string recordingText;
};

struct PanelResult {
  bool changed = false;  // a control edited the state
  std::vector<ui::Command> commands;
  // How far the widest row reaches past the sidebar's inner edge, pixels; 0 when every row
  // fits. A row that does not is cut, and scrolls the sidebar sideways.
  float overflowPx = 0.0f;
  // While the sheet's handle is held: how far the pointer has gone from where it was
  // pressed, pixels (down positive).
  std::optional<float> sheetDragPx;
};

// The sidebar at `layout`: readouts from `view` (the view of `state`), controls editing
// `state`.
PanelResult drawSidebar(const FrameLayout& layout, AppState& state, const Labs& labs,
                        const LabView& view, ImFont* bigFont, const PanelOptions& options = {});

// The same sidebar for a state that cannot change (snapshots): drawn on a copy, so a
// snapshot shows exactly what the window shows for that state.
void drawPanels(const FrameLayout& layout, const AppState& state, const LabView& view,
                ImFont* bigFont = nullptr, const Labs& labs = registry());

// The command of a camera view's button and key.
ui::Command cameraCommand(CameraView view);

}  // namespace gimbal::labs
