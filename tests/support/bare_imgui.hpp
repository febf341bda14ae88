// A GoogleTest fixture with a bare ImGui context (no GL, no window): for tests that run
// panel or widget code and look at the draw lists it produces.
#pragma once

#include <gtest/gtest.h>
#include <imgui.h>

#include "imgui_context.hpp"

namespace gimbal::test {

class BareImGui : public ::testing::Test {
 protected:
  void SetUp() override { context_ = createBareImGui(); }
  void TearDown() override { ImGui::DestroyContext(context_); }

 private:
  ImGuiContext* context_ = nullptr;
};

}  // namespace gimbal::test
