// The gimbal lab's step-through (the state's "turns", its keys and its play) and Euler's
// axis.
#include <gtest/gtest.h>

#include <string>

#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "state_error.hpp"

namespace gimbal::labs::gimbal_lab {
namespace {

AppState stepThrough(double turns) {
  AppState s;
  s.lab = "gimbal";
  s.section<GimbalState>().turns = turns;
  return s;
}

std::string errorOf(const std::string& section) { return test::stateErrorOf("gimbal", section); }

// The lab's own key `keys` ("T", "Shift+T") applied to `s`.
void press(GimbalLab& lab, AppState& s, const std::string& keys) {
  for (const LabKey& k : lab.keys()) {
    if (keys == k.keys) return k.apply(s);
  }
  FAIL() << "no key " << keys;
}

TEST(GimbalTurns, RoundTripThroughTheStateFileAndDefaultToTheWholeRotation) {
  EXPECT_EQ(AppState{}.section<GimbalState>().turns, kAllTurns);
  const AppState loaded = labs::stateFromJson(labs::stateToJson(stepThrough(1.25)), AppState{});
  EXPECT_EQ(loaded.section<GimbalState>().turns, 1.25);
}

TEST(GimbalEulerAxis, RoundTripsThroughTheStateFileAndEShowsIt) {
  GimbalLab lab;
  AppState s = stepThrough(kAllTurns);
  EXPECT_FALSE(s.section<GimbalState>().eulerAxis);
  press(lab, s, "E");
  EXPECT_TRUE(s.section<GimbalState>().eulerAxis);
  const AppState loaded = labs::stateFromJson(labs::stateToJson(s), AppState{});
  EXPECT_TRUE(loaded.section<GimbalState>().eulerAxis);
  EXPECT_NE(errorOf(R"({"euler_axis": 1})").find("gimbal"), std::string::npos);
}

TEST(GimbalTurns, OutsideNoneToThreeIsNamed) {
  for (const char* bad : {R"({"turns": 3.5})", R"({"turns": -0.5})", R"({"turns": 1e300})"}) {
    EXPECT_NE(errorOf(bad).find("gimbal.turns must be within [0, 3]"), std::string::npos)
        << bad << ": " << errorOf(bad);
  }
  EXPECT_NE(errorOf(R"({"turns": "two"})").find("gimbal.turns"), std::string::npos);
}

TEST(GimbalTurns, TAddsATurnAndWrapsShiftTTakesOneBack) {
  GimbalLab lab;
  AppState s = stepThrough(kAllTurns);
  double& turns = s.section<GimbalState>().turns;
  press(lab, s, "T");
  EXPECT_EQ(turns, 0.0);
  press(lab, s, "T");
  EXPECT_EQ(turns, 1.0);
  turns = 1.4;  // part way: T finishes the turn in progress, Shift+T undoes it
  press(lab, s, "T");
  EXPECT_EQ(turns, 2.0);
  turns = 1.4;
  press(lab, s, "Shift+T");
  EXPECT_EQ(turns, 1.0);
  turns = 0.0;
  press(lab, s, "Shift+T");
  EXPECT_EQ(turns, 0.0);
}

// In the step-through Space plays the turns in order (each in a second, held 0.6 s); with
// the whole rotation shown it plays the β sweep, as before.
TEST(GimbalTurns, SpacePlaysTheTurnsInTheStepThroughAndTheSweepOtherwise) {
  GimbalLab lab;
  AppState s = stepThrough(2.0);
  EXPECT_STREQ(lab.playNoun(s), "turns");
  lab.setPlaying(s, true);
  lab.step(s, 0.3, {});
  EXPECT_EQ(s.section<GimbalState>().turns, 0.0);  // it starts from none, held
  lab.step(s, 0.8, {});                            // 1.1 s: half the first turn
  EXPECT_NEAR(s.section<GimbalState>().turns, 0.5, 1e-12);
  lab.step(s, 3.9, {});  // 5.0 s: all three, held, still saying what it plays
  EXPECT_EQ(s.section<GimbalState>().turns, kAllTurns);
  EXPECT_STREQ(lab.playNoun(s), "turns");
  EXPECT_EQ(s.section<GimbalState>().betaDeg, 20.0);

  lab.setPlaying(s, false);
  EXPECT_STREQ(lab.playNoun(s), "sweep");
  lab.setPlaying(s, true);
  lab.step(s, 1.5, {});  // half way up to the first lock
  EXPECT_NEAR(s.section<GimbalState>().betaDeg, 45.0, 1e-9);
  EXPECT_EQ(s.section<GimbalState>().turns, kAllTurns);
}

TEST(GimbalTurns, ARecordingOfTheStepThroughIsOneCycleOfTheTurns) {
  const GimbalLab lab;
  const std::vector<AppState> frames = lab.playFrames(stepThrough(0.0), 10.0);
  ASSERT_EQ(frames.size(), 60u);  // 6 s at 10 frames a second
  EXPECT_EQ(frames.front().section<GimbalState>().turns, 0.0);
  EXPECT_NEAR(frames[16].section<GimbalState>().turns, 1.0, 1e-12);
  EXPECT_EQ(frames.back().section<GimbalState>().turns, kAllTurns);
}

}  // namespace
}  // namespace gimbal::labs::gimbal_lab
