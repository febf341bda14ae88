#include "window/help.hpp"

#include <imgui.h>

#include "window/key_bindings.hpp"

namespace gimbal::window {

void drawHelpOverlay(labs::Lab& lab, bool& open) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  const std::string title = std::string("Help: keyboard and mouse (") + lab.title() + ")###help";
  if (ImGui::Begin(title.c_str(), &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                       ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const HelpRow& row : helpRows(lab)) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row.keys.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(row.action.c_str());
      }
      ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Mouse on the scene: left-drag orbits, right-drag pans, wheel zooms.");
    ImGui::TextUnformatted(
        "A part lit under the pointer (a ring, the gun, its aim) turns with it.");
    ImGui::TextUnformatted("Shift snaps a turned part to 5°.");
    ImGui::TextUnformatted("Sliders: drag, or Ctrl+click to type an exact value.");
  }
  ImGui::End();
}

}  // namespace gimbal::window
