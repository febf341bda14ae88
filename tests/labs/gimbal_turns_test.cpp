// The gimbal lab's step-through (the state's "turns", its keys and its play) and Euler's
// axis.
#include <gtest/gtest.h>

#include <string>

#include "bare_imgui.hpp"
#include "finite_numbers.hpp"
#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "state/presets.hpp"

namespace gimbal::labs::gimbal_lab {
namespace {

AppState stepThrough(double turns) {
  AppState s;
  s.lab = "gimbal";
  s.section<GimbalState>().turns = turns;
  return s;
}

std::string errorOf(const std::string& section) {
  try {
    labs::stateFromJson(R"({"gimbal": )" + section + "}", AppState{});
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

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

// What the readouts say, as the sidebar draws them.
class StepThroughPanels : public test::BareImGui {
 protected:
  std::string textOf(const AppState& s) {
    return test::panelText(s, *registry().of(s.lab).view(s));
  }
};

#define EXPECT_SAYS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST_F(StepThroughPanels, TheProductGrowsFactorByFactorAndTheLockIsNamed) {
  AppState s = labs::stateFromJson(presetJson("gimbal-steps-lock"), AppState{});
  const std::string two = textOf(s);
  EXPECT_SAYS(two, "turn by turn: 2 of 3 turns made");
  EXPECT_SAYS(two, "R = Rz(α)·Ry(β) = Rz(40.0°)·Ry(90.0°)");
  EXPECT_SAYS(two, "q = qz(α) ⊗ qy(β)");
  EXPECT_SAYS(two, "P1 ⊗ q2 = Q(q2)·P1");
  EXPECT_SAYS(two, "turn 3's axis lies on turn 1's: turns 1 and 3 act as one");  // only α−γ counts
  s.section<GimbalState>().turns = 1.5;
  const std::string half = textOf(s);
  EXPECT_SAYS(half, "turn by turn: 1 of 3 made, turn 2 at 50 %");
  EXPECT_SAYS(half, "Rz(40.0°)·Ry(45.0°)");
  EXPECT_EQ(half.find("act as one"), std::string::npos) << "not before turn 3";
  // Extrinsic: the later turn on the left.
  const std::string fixed =
      textOf(labs::stateFromJson(presetJson("gimbal-steps-extrinsic"), AppState{}));
  EXPECT_SAYS(fixed, "R = Ry(β)·Rx(α) = Ry(60.0°)·Rx(30.0°)");
  EXPECT_SAYS(fixed, "q2 ⊗ P1 = Q(P1)·q2");
}

TEST_F(StepThroughPanels, EulersTheoremIsWrittenOutWithItsNumbers) {
  const std::string text = textOf(labs::stateFromJson(presetJson("gimbal-euler-axis"), AppState{}));
  // ZYX (20°, 20°, 70°): one turn of 71.466° about (0.9102, 0.4078, 0.0719) (convert).
  EXPECT_SAYS(text, "Euler's theorem: R is one turn of φ = 71.5° about a");
  EXPECT_SAYS(text, "R·a = ( 0.9102,  0.4078,  0.0719) = a");
  EXPECT_SAYS(text, "trace R = 1.6357 = 1 + 2 cos φ = 1.6357");
}

TEST_F(StepThroughPanels, TheRatesLabShowsItsRateMatrix) {
  // rates-near-lock at t = 2 s: Z-Y-X at β = 60°, γ = 180°.
  const std::string text = textOf(labs::stateFromJson(presetJson("rates-near-lock"), AppState{}));
  EXPECT_SAYS(text, "det E = -0.5000 = −cos β");
  EXPECT_SAYS(text, "E⁻¹ =");
  EXPECT_SAYS(text, "-2.00");
}

}  // namespace
}  // namespace gimbal::labs::gimbal_lab
