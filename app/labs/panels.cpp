#include "labs/panels.hpp"

#include <imgui_internal.h>  // the window's content extent, for PanelResult::overflowPx

#include <algorithm>
#include <string>

namespace gimbal::labs {

using ui::Command;

namespace {

// The sidebar's width at size unit 1: the widest readout (the gimbal's matrix and ε rows)
// fits without a scrollbar.
constexpr float kSidebarWidth = 520.0f;
// It never takes more than this share of the framebuffer, so the scene keeps the rest.
constexpr float kMaxSidebarShare = 0.42f;

void button(PanelResult& result, const char* label, Command command, bool sameLine = true) {
  if (sameLine) ui::sameLineIfFits(ui::buttonWidth(label));
  if (ImGui::Button(label)) result.commands.push_back(command);
}

// A collapsible section, open at first.
bool section(const char* title) {
  ImGui::SetNextItemOpen(true, ImGuiCond_FirstUseEver);
  return ui::collapsingHeader(title);
}

void scenePicker(AppState& state, const Labs& labs, PanelResult& result) {
  ImGui::SetNextItemWidth(260 * ui::uiUnit());
  if (ImGui::BeginCombo("scene", labs.of(state.lab).title())) {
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

FrameLayout frameLayout(int width, int height, float unit, bool panels, bool sidebarRight) {
  FrameLayout layout;
  layout.scene = {0, 0, width, height};
  layout.sidebar = panels;
  if (!panels) return layout;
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
  ImGui::SetNextWindowPos(layout.sidebarPosition, ImGuiCond_Always);
  ImGui::SetNextWindowSize(layout.sidebarSize, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(1.0f);
  constexpr ImGuiWindowFlags kFlags =
      ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_HorizontalScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("Gimbal Lab panels", nullptr, kFlags)) {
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
