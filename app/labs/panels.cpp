#include "labs/panels.hpp"

#include <imgui_internal.h>  // the window's content extent, for PanelResult::overflowPx

#include <algorithm>
#include <cmath>
#include <string>

namespace gimbal::labs {

using ui::Command;

namespace {

// The sidebar's width at size unit 1: the widest readout (the gimbal's matrix and ε rows)
// fits without a scrollbar.
constexpr float kSidebarWidth = 520.0f;
// It never takes more than this share of the framebuffer, so the scene keeps the rest.
constexpr float kMaxSidebarShare = 0.42f;
// The portrait sheet's handle, at size unit 1: tall enough for a finger.
constexpr float kSheetHandle = 24.0f;

// The bar across the top of the portrait sheet that a drag (a finger) moves up or down:
// while it is held, how far from where it was pressed. (Not the pointer's motion frame by
// frame: a finger's press comes with a jump from wherever the pointer was.)
std::optional<float> sheetHandle(const FrameLayout& layout) {
  const float u = ui::uiUnit();
  ImGui::SetNextWindowPos(
      ImVec2(layout.sidebarPosition.x, layout.sidebarPosition.y - layout.sheetHandle),
      ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(layout.sidebarSize.x, layout.sheetHandle), ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                      ImGuiWindowFlags_NoSavedSettings |
                                      ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  std::optional<float> dragged;
  if (ImGui::Begin("panel sheet handle", nullptr, kFlags)) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##handle", ImVec2(layout.sidebarSize.x, layout.sheetHandle));
    if (ImGui::IsItemHovered() || ImGui::IsItemActive()) {
      ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeNS);
    }
    if (ImGui::IsItemActive()) dragged = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.0f).y;
    const float middle = at.x + layout.sidebarSize.x / 2, y = at.y + layout.sheetHandle / 2;
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(middle - 28 * u, y - 3 * u),
                                              ImVec2(middle + 28 * u, y + 3 * u),
                                              ImGui::GetColorU32(ImGuiCol_TextDisabled), 3 * u);
  }
  ImGui::End();
  ImGui::PopStyleVar();
  return dragged;
}

void button(PanelResult& result, const char* label, Command command, bool sameLine = true) {
  if (sameLine) ui::sameLineIfFits(ui::buttonWidth(label));
  if (ui::button(label)) result.commands.push_back(command);
}

// A collapsible section, open at first.
bool section(const char* title) {
  ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
  return ui::collapsingHeader(title);
}

void scenePicker(AppState& state, const Labs& labs, PanelResult& result) {
  if (ImGui::BeginCombo(ui::placeSlider("scene", 260 * ui::uiUnit()).label.c_str(),
                        labs.of(state.lab).title())) {
    for (const auto& lab : labs.all()) {
      const bool shown = lab.get() == &labs.of(state.lab);
      if (ImGui::Selectable(lab->title(), shown) && !shown) {
        state.lab = lab->name();
        result.changed = true;
      }
    }
    ImGui::EndCombo();
  }
}

void drawControls(AppState& state, const Labs& labs, const PanelOptions& options,
                  PanelResult& result) {
  if (!section("Controls")) return;
  scenePicker(state, labs, result);
  ImGui::Separator();
  const Lab& lab = labs.of(state.lab);
  ui::Widgets widgets{options.widgetRects};
  lab.drawControls(state, widgets);
  result.changed |= widgets.changed;
  ImGui::Separator();
  button(result, "reset", Command::Reset, false);
  const std::string play = std::string(options.playing ? "pause " : "play ") + lab.playNoun(state);
  button(result, play.c_str(), Command::TogglePlay);
  ImGui::Text("camera");
  for (const CameraPreset& preset : lab.cameraPresets()) {
    button(result, preset.name, cameraCommand(preset.view));
  }
  button(result, "lessons", Command::ToggleLessons, false);
  button(result, "help (F1)", Command::ToggleHelp);
  button(result, "panels left/right", Command::ToggleSidebarSide);
  button(result, "save", Command::SaveState, false);
  button(result, "load", Command::LoadState);
  button(result, "screenshot", Command::Screenshot);
  if (options.recording) {
    ImGui::ProgressBar(*options.recording, ImVec2(-1.0f, 0.0f), options.recordingText.c_str());
    button(result, "cancel recording", Command::Record, false);
  } else {
    button(result, "record GIF", Command::Record);
  }
  if (options.copyLink) button(result, "copy link", Command::CopyLink);
}

}  // namespace

FrameLayout frameLayout(int width, int height, float unit, bool panels, bool sidebarRight,
                        float sheetShare) {
  FrameLayout layout;
  layout.scene = {0, 0, width, height};
  layout.sidebar = panels;
  if (!panels) return layout;
  if (height > width) {
    const float share = std::clamp(sheetShare, kMinSheetShare, kMaxSheetShare);
    const int sheet = static_cast<int>(std::lround(share * static_cast<float>(height)));
    layout.sheet = true;
    layout.sheetHandle = std::round(kSheetHandle * unit);
    layout.scene = {0, 0, width, height - sheet};
    layout.sidebarPosition = ImVec2(0.0f, static_cast<float>(height - sheet) + layout.sheetHandle);
    layout.sidebarSize =
        ImVec2(static_cast<float>(width), static_cast<float>(sheet) - layout.sheetHandle);
    return layout;
  }
  const int side = static_cast<int>(std::min(kSidebarWidth * unit, kMaxSidebarShare * width));
  layout.sidebarPosition = ImVec2(sidebarRight ? static_cast<float>(width - side) : 0.0f, 0.0f);
  layout.sidebarSize = ImVec2(static_cast<float>(side), static_cast<float>(height));
  layout.scene = {sidebarRight ? 0 : side, 0, width - side, height};
  return layout;
}

ui::Command cameraCommand(CameraView view) {
  switch (view) {
    case CameraView::Auto:
      return Command::CameraAuto;
    case CameraView::CloseUp:
      return Command::CameraCloseUp;
    case CameraView::Side:
      return Command::CameraSide;
    case CameraView::Top:
      return Command::CameraTop;
  }
  return Command::CameraAuto;
}

PanelResult drawSidebar(const FrameLayout& layout, AppState& state, const Labs& labs,
                        const LabView& view, ImFont* bigFont, const PanelOptions& options) {
  PanelResult result;
  if (!layout.sidebar) return result;
  if (layout.sheet) result.sheetDragPx = sheetHandle(layout);
  ImGui::SetNextWindowPos(layout.sidebarPosition, ImGuiCond_Always);
  ImGui::SetNextWindowSize(layout.sidebarSize, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  constexpr ImGuiWindowFlags kFlags =
      ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_HorizontalScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin(kPanelsWindow, nullptr, kFlags)) {
    const Lab& lab = labs.of(state.lab);
    if (section(lab.title())) view.drawReadout({bigFont, options.highContrast});
    if (options.lessons && options.lessonsOpen && *options.lessonsOpen) {
      result.changed |= options.lessons(*options.lessonsOpen);
    }
    drawControls(state, labs, options, result);
    // The rows' extent this frame, against the width they have beside a vertical scrollbar
    // (the work rectangle would widen to the rows: the window scrolls sideways).
    const ImGuiWindow* window = ImGui::GetCurrentWindow();
    const float rows = window->DC.CursorMaxPos.x - window->DC.CursorStartPos.x;
    const float room = window->InnerRect.GetWidth() - 2.0f * window->WindowPadding.x;
    result.overflowPx = std::max(0.0f, rows - room);
    // A drag on the panels' background (not on a control) scrolls them: one finger on a
    // phone or a tablet, which has no wheel and barely a scrollbar.
    // (ImGui makes a press on the background the window's own move, though it cannot move.)
    const ImGuiID active = ImGui::GetActiveID();
    if (ImGui::IsWindowHovered(ImGuiHoveredFlags_AllowWhenBlockedByActiveItem) &&
        ImGui::IsMouseDragging(ImGuiMouseButton_Left) &&
        (active == 0 || active == window->MoveId)) {
      ImGui::SetScrollY(ImGui::GetScrollY() - ImGui::GetIO().MouseDelta.y);
    }
  }
  ImGui::End();
  return result;
}

void drawPanels(const FrameLayout& layout, const AppState& state, const LabView& view,
                ImFont* bigFont, const Labs& labs) {
  AppState copy = state;
  drawSidebar(layout, copy, labs, view, bigFont);
}

}  // namespace gimbal::labs
