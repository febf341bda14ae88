#include "ui/theme.hpp"

#include <imgui.h>

namespace gimbal::ui {

void applyTheme(bool highContrast, float sizeScale) {
  ImGuiStyle style;  // ImGui's defaults, dark colours: what the overlay starts with
  if (highContrast) {
    ImVec4* c = style.Colors;
    const ImVec4 black(0, 0, 0, 1), white(1, 1, 1, 1), yellow(1.0f, 0.9f, 0.0f, 1);
    const ImVec4 grey(0.25f, 0.25f, 0.25f, 1), blue(0.0f, 0.25f, 0.75f, 1);
    c[ImGuiCol_Text] = white;
    c[ImGuiCol_TextDisabled] = ImVec4(0.85f, 0.85f, 0.85f, 1);
    c[ImGuiCol_WindowBg] = black;
    c[ImGuiCol_PopupBg] = black;
    c[ImGuiCol_Border] = white;
    c[ImGuiCol_TitleBg] = c[ImGuiCol_TitleBgActive] = c[ImGuiCol_TitleBgCollapsed] = blue;
    c[ImGuiCol_FrameBg] = grey;
    c[ImGuiCol_FrameBgHovered] = c[ImGuiCol_FrameBgActive] = ImVec4(0.4f, 0.4f, 0.4f, 1);
    c[ImGuiCol_SliderGrab] = c[ImGuiCol_SliderGrabActive] = yellow;
    c[ImGuiCol_CheckMark] = yellow;
    c[ImGuiCol_Button] = blue;
    c[ImGuiCol_ButtonHovered] = c[ImGuiCol_ButtonActive] = ImVec4(0.1f, 0.45f, 1.0f, 1);
    c[ImGuiCol_Header] = c[ImGuiCol_HeaderHovered] = c[ImGuiCol_HeaderActive] = blue;
    c[ImGuiCol_Separator] = white;
    c[ImGuiCol_PlotHistogram] = yellow;
    c[ImGuiCol_TableBorderStrong] = c[ImGuiCol_TableBorderLight] = white;
    style.WindowBorderSize = 2.0f;
    style.FrameBorderSize = 1.0f;
  }
  // The keyboard's focus (F2) in the questions' yellow, to be seen from the back row.
  style.Colors[ImGuiCol_NavHighlight] = ImVec4(1.0f, 0.85f, 0.3f, 1.0f);
  style.ScaleAllSizes(sizeScale);
  ImGui::GetStyle() = style;
}

}  // namespace gimbal::ui
