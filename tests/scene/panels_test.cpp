// The panels run on a bare ImGui context (no GL): the draw lists they produce are checked
// for the colours that carry meaning.
#include "labs/panels.hpp"

#include <gtest/gtest.h>
#include <imgui.h>

#include "bare_imgui.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/gunner/gunner_state.hpp"

namespace gimbal::labs {
namespace {

class Panels : public test::BareImGui {
 protected:
  // Runs the panels and returns whether any vertex of the frame has `color`. An
  // auto-sized window is measured, not drawn, on its first frame: the second is checked.
  bool drawsColor(const AppState& state, const ImVec4& color) {
    for (int frame = 0; frame < 2; ++frame) {
      ImGui::NewFrame();
      drawPanels(frameLayout(1280, 720, 1.0f, true, false), state,
                 *registry().of(state.lab).view(state));
      ImGui::Render();
    }
    const ImU32 wanted = ImGui::ColorConvertFloat4ToU32(color);
    const ImDrawData* data = ImGui::GetDrawData();
    EXPECT_GT(data->TotalVtxCount, 0);
    for (int l = 0; l < data->CmdListsCount; ++l) {
      for (const ImDrawVert& v : data->CmdLists[l]->VtxBuffer) {
        if (v.col == wanted) return true;
      }
    }
    return false;
  }
};

const ImVec4 kGreen{0.35f, 0.90f, 0.40f, 1.0f};
const ImVec4 kRed{1.00f, 0.30f, 0.25f, 1.0f};
const ImVec4 kMagenta{1.00f, 0.10f, 0.90f, 1.0f};
const ImVec4 kAmber{1.00f, 0.72f, 0.20f, 1.0f};

AppState gunner(double elevation) {
  AppState s;
  s.lab = "gunner";
  s.section<GunnerState>().elevationDeg = elevation;
  return s;
}

AppState gimbal(double beta, bool passive = false) {
  AppState s;
  s.lab = "gimbal";
  s.section<GimbalState>().sequence = *EulerSequence::parse("ZYX");
  s.section<GimbalState>().alphaDeg = 40;
  s.section<GimbalState>().betaDeg = beta;
  s.section<GimbalState>().gammaDeg = 15;
  s.section<GimbalState>().passive = passive;
  return s;
}

TEST_F(Panels, EffectiveDofTurnsFromGreenToRedAtTheZenith) {
  EXPECT_TRUE(drawsColor(gunner(25), kGreen));
  EXPECT_FALSE(drawsColor(gunner(25), kRed));
  EXPECT_TRUE(drawsColor(gunner(90), kRed));
  EXPECT_FALSE(drawsColor(gunner(90), kGreen));
}

TEST_F(Panels, LockHighlightAppearsInTheGimbalPanelOnlyAtLock) {
  for (bool passive : {false, true}) {
    EXPECT_TRUE(drawsColor(gimbal(90, passive), kMagenta)) << passive;
    EXPECT_TRUE(drawsColor(gimbal(-90, passive), kMagenta)) << passive;
    EXPECT_FALSE(drawsColor(gimbal(89, passive), kMagenta)) << passive;
    EXPECT_FALSE(drawsColor(gimbal(20, passive), kMagenta)) << passive;
  }
}

TEST_F(Panels, TwoDofNearlyOneIsAmberBelowCosEOfTwoHundredths) {
  // cos 89.99° = 0.00017 < 0.02: "2 (nearly 1)" in amber; cos 88° = 0.035: plain green 2.
  EXPECT_TRUE(drawsColor(gunner(89.99), kAmber));
  EXPECT_FALSE(drawsColor(gunner(89.99), kGreen));
  EXPECT_FALSE(drawsColor(gunner(88), kAmber));
  EXPECT_TRUE(drawsColor(gunner(88), kGreen));
}

TEST_F(Panels, ApolloLampsLightStrictlyPastSeventyAndEightyFiveDegrees) {
  // docs/math.md §6: the lamp past 70°, the coarse align past 85°; at exactly 70° and 85°
  // not yet. The lit lamps are the only amber and red in the panel there.
  EXPECT_FALSE(drawsColor(gimbal(70.0), kAmber));
  EXPECT_TRUE(drawsColor(gimbal(70.000001), kAmber));
  EXPECT_TRUE(drawsColor(gimbal(-70.000001), kAmber));
  EXPECT_FALSE(drawsColor(gimbal(85.0), kRed));
  EXPECT_TRUE(drawsColor(gimbal(85.000001), kRed));
  EXPECT_FALSE(drawsColor(gimbal(20.0), kAmber));
}

TEST(WrapLines, BreaksOnlyBetweenWordsSoNumbersStayWhole) {
  const std::string text = "distance to lock 0.010° and σ2 = 0.000175, candidates 1.0034 2.9966";
  const auto measure = [](std::string_view s) { return static_cast<float>(s.size()); };
  for (float width = 4.0f; width < 40.0f; width += 1.0f) {
    const std::vector<std::string> lines = ui::wrapLines(text, width, measure);
    std::string joined;
    for (const std::string& line : lines) {
      joined += (joined.empty() ? "" : " ") + line;
      // A line is wider only when it is a single word, or one with the "=" after it.
      if (measure(line) > width) {
        std::string unglued = line;
        for (std::size_t at; (at = unglued.find(" =")) != std::string::npos;)
          unglued.replace(at, 2, "=");
        EXPECT_EQ(unglued.find(' '), std::string::npos) << line;
      }
      EXPECT_NE(line.back(), '.') << width;   // never "0." / "000"
      EXPECT_NE(line.front(), '=') << width;  // never "σ2" / "= 0.000175"
    }
    EXPECT_EQ(joined, text) << width;
  }
  // A number keeps its unit: "13.8 °/s" is not broken after 13.8.
  for (const std::string& line : ui::wrapLines("rate 13.8 °/s now", 9.0f, measure)) {
    EXPECT_NE(line.rfind("°", 0), 0u) << line;
  }
  EXPECT_EQ(ui::wrapLines("one\ntwo", 100.0f, measure), (std::vector<std::string>{"one", "two"}));
  // A product wider than the line breaks after a factor's "·", and only there.
  const std::string product = "R = Rz(40.0°)·Ry(60.0°)·Rx(30.0°)";
  const std::vector<std::string> factors = ui::wrapLines(product, 15.0f, measure);
  EXPECT_EQ(factors, (std::vector<std::string>{"R =", "Rz(40.0°)·", "Ry(60.0°)·", "Rx(30.0°)"}));
  // Spaces in a row, and at the start and the end, part empty words (ASan saw one read).
  EXPECT_EQ(ui::wrapLines("  at  φ ", 100.0f, measure), (std::vector<std::string>{"at  φ"}));
}

}  // namespace
}  // namespace gimbal::labs
