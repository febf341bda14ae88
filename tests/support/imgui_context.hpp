// A bare ImGui context (no GL, no window), for tests and fuzzers that run panel code.
#pragma once

#include <imgui.h>

namespace gimbal::test {

// A current ImGui context of 1280×720 at 60 Hz, without an ini file, its font atlas built,
// drawing as the app's renderer does.
inline ImGuiContext* createBareImGui() {
  ImGuiContext* context = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(1280, 720);
  io.DeltaTime = 1.0f / 60;
  io.IniFilename = nullptr;
  // As the OpenGL backend: a long plot's vertices go past 16-bit indices in one draw list.
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  unsigned char* pixels;
  int w, h;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  return context;
}

}  // namespace gimbal::test
