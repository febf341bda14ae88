// docs/architecture.md's "Adding a lab", followed with a lab from the test directory
// (throwaway/): with its folder and one registration, and no shared file edited, the state
// file, the registry's order, the sidebar and the lessons take it in. Its headless frame is
// tests/render/labs_render_test.cpp's.
#include <gtest/gtest.h>

#include "bare_imgui.hpp"
#include "labs/lessons.hpp"
#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "throwaway/throwaway_lab.hpp"

namespace gimbal::labs::throwaway {
namespace {

TEST(NewLab, ComesAfterTheBuiltInLabsInTheRegistrysOrder) {
  const auto labs = labsWithThrowaway();
  ASSERT_EQ(labs->all().size(), registry().all().size() + 1);
  EXPECT_STREQ(labs->all().back()->name(), "throwaway");
  EXPECT_NE(labs->named("throwaway"), nullptr);
  EXPECT_NE(labs->namesText().find(", throwaway"), std::string::npos);
  EXPECT_EQ(labs->after(registry().all().back()->name()), "throwaway");  // Tab
  EXPECT_EQ(labs->after("throwaway"), registry().all().front()->name());
  // The registry of the app itself does not know it: nothing shared was edited.
  EXPECT_EQ(registry().named("throwaway"), nullptr);
}

TEST(NewLab, ItsSectionIsReadWrittenAndCheckedByTheStateFile) {
  const auto labs = labsWithThrowaway();
  const AppState s =
      stateFromJson(R"({"scene": "throwaway", "throwaway": {"angle": 30}})", AppState{}, *labs);
  EXPECT_EQ(s.lab, "throwaway");
  EXPECT_EQ(s.section<ThrowawayState>().angleDeg, 30.0);
  // Written with every other lab's section, and read back the same.
  const std::string text = stateToJson(s, 2, *labs);
  EXPECT_NE(text.find("\"throwaway\": {\n    \"angle\": 30.0"), std::string::npos) << text;
  EXPECT_EQ(stateToJson(stateFromJson(text, AppState{}, *labs), 2, *labs), text);
  // Its limits and keys, in one line each, as every lab's.
  try {
    stateFromJson(R"({"throwaway": {"angle": 200}})", AppState{}, *labs);
    ADD_FAILURE() << "an angle of 200 was accepted";
  } catch (const StateError& e) {
    EXPECT_STREQ(e.what(), "throwaway.angle must be within [-180, 180]");
  }
  EXPECT_THROW(stateFromJson(R"({"throwaway": {"angel": 1}})", AppState{}, *labs), StateError);
  // Without it registered, its scene is unknown.
  EXPECT_THROW(stateFromJson(R"({"scene": "throwaway"})", AppState{}), StateError);
}

TEST(NewLab, ItsLessonFileLoadsAfterTheBuiltInStepsSetsItUpAndAnswersFromItsReadout) {
  auto labs = labsWithThrowaway();
  std::vector<LessonChapter> chapters = builtinLessons();
  chapters.push_back(loadLessonFile(THROWAWAY_LESSONS, *labs));
  Lessons lessons(*labs, chapters);
  Labs builtIn;
  EXPECT_EQ(lessons.stepCount(), Lessons(builtIn).stepCount() + 1);
  AppState s;
  lessons.go(lessons.stepCount() - 1, s);
  EXPECT_STREQ(lessons.stepLab().name(), "throwaway");
  EXPECT_EQ(s.lab, "throwaway");
  EXPECT_EQ(s.section<ThrowawayState>().angleDeg, 42.0);
  EXPECT_NO_THROW(validateState(s, *labs));
  const std::vector<AnswerText> answer =
      renderAnswer(lessons.current(), lessons.stepLab(), s, *labs);
  ASSERT_EQ(answer.size(), 1u);
  EXPECT_EQ(answer[0].text, "42°");
  // Without the lab registered, the file names an unknown lab.
  Labs without;
  EXPECT_THROW(loadLessonFile(THROWAWAY_LESSONS, without), LessonFileError);
}

class NewLabPanels : public test::BareImGui {};

TEST_F(NewLabPanels, TheSidebarShowsItsControlsAndItsParameterMoves) {
  auto labs = labsWithThrowaway();
  AppState s;
  s.lab = "throwaway";
  const Lab& lab = labs->of(s.lab);
  const FrameLayout layout = frameLayout(1280, 720, 1.0f, true, false);
  ui::WidgetRects rects;
  PanelOptions options;
  options.widgetRects = &rects;
  ImGui::NewFrame();
  drawSidebar(layout, s, *labs, *lab.view(s), nullptr, options);
  ImGui::EndFrame();
  EXPECT_EQ(rects.count("angle"), 1u) << "its own slider is in the Controls";
  // --sweep and the arrow keys reach its section through its parameters.
  lab.parameters().front().field(s) = -75.0;
  EXPECT_EQ(s.section<ThrowawayState>().angleDeg, -75.0);
}

}  // namespace
}  // namespace gimbal::labs::throwaway
