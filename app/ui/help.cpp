#include "ui/help.hpp"

#include <imgui.h>

#include "ui/panels.hpp"

namespace gimbal::ui {

const std::vector<Shortcut>& shortcuts() {
  static const std::vector<Shortcut> list = {
      {"F1", "show or hide this help"},
      {"Tab", "switch scene: gunner's mount / Euler gimbal"},
      {"← →", "azimuth (gunner) or α (gimbal), 1° (Shift: 10°)"},
      {"↑ ↓", "elevation (gunner) or β (gimbal), 1° (Shift: 10°)"},
      {"[ ]", "γ, 1° (Shift: 10°)"},
      {", .", "α and γ together, 5°: at β = 90° the body does not move"},
      {"0 1 2 3 4", "snap elevation (gunner) or β (gimbal) to 0°, 25°, 80°, 90°, −90°"},
      {"S / Shift+S", "next / previous Euler sequence"},
      {"I", "intrinsic / extrinsic"},
      {"P", "active R / passive C = Rᵀ"},
      {"R", "reset to the state the window started with"},
      {"Space", "play / pause the sweep (elevation 0→90→0, β through ±90°)"},
      {"F5 F6 F7 F8", "camera: auto, gunner's eye, side, top"},
      {"L", "lessons panel"},
      {"N / B, Enter", "next / previous lesson step, reveal the answer"},
      {"T", "try-to-aim: start / stop the target crossing"},
      {"A", "try-to-aim: auto-gunner on / off"},
      {"← → ↑ ↓ (try-to-aim)", "swing the ring and the gun at their rate limits"},
      {"U", "hide / show the panels"},
      {"H", "high-contrast theme"},
      {"Ctrl + / Ctrl −, Ctrl 0", "font scale up / down, back to 1"},
      {"F11", "fullscreen"},
      {"Ctrl+S / Ctrl+O", "save / load the state file"},
      {"F12", "save a screenshot PNG"},
      {"Esc", "close help; Ctrl+Q quits"},
  };
  return list;
}

void drawHelpOverlay(bool& open) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  if (ImGui::Begin("Help: keyboard and mouse", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                       ImGuiWindowFlags_NoCollapse)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const Shortcut& s : shortcuts()) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(s.action);
      }
      ImGui::EndTable();
    }
    ImGui::Separator();
    ImGui::TextUnformatted("Mouse on the scene: left-drag orbits, right-drag pans, wheel zooms.");
    ImGui::TextUnformatted("Try-to-aim: left-drag on the sky points the gun.");
    ImGui::TextUnformatted("Sliders: drag, or Ctrl+click to type an exact value.");
  }
  ImGui::End();
}

}  // namespace gimbal::ui
