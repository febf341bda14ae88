// The platform lab without GL: its state section, its kept run against a fresh core run bit
// for bit, the presets' claims (the lamp on platform-pitch-over, the lock on platform-lock),
// the lessons' numbers, its play, and what its scene draws.
#include "labs/platform/platform_lab.hpp"

#include <gtest/gtest.h>

#include "labs/platform/platform_scene.hpp"
#include "labs/platform/platform_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "lesson_step.hpp"
#include "scene/models.hpp"
#include "state/presets.hpp"
#include "state_error.hpp"

namespace gimbal::labs::platform {
namespace {

const PlatformLab& lab() { return dynamic_cast<const PlatformLab&>(registry().of("platform")); }

AppState preset(const char* name) { return labs::stateFromJson(presetJson(name), AppState{}); }

PlatformModel modelOf(const AppState& s) { return PlatformLabView::of(*lab().view(s)); }

std::string errorOf(const std::string& section) { return test::stateErrorOf("platform", section); }

TEST(PlatformState, EveryFieldRoundTripsThroughTheStateFile) {
  AppState s;
  s.lab = "platform";
  PlatformState& p = s.section<PlatformState>();
  p.path = PlatformPath::Rates;
  p.ratesDegPerS = {1.5, -2.25, 3.0};
  p.servoLimitDegPerS = 12.5;
  p.view = PlatformView::Four;
  p.duration = 33.0;
  p.time = 7.25;
  const PlatformState loaded =
      labs::stateFromJson(labs::stateToJson(s), AppState{}).section<PlatformState>();
  EXPECT_EQ(loaded.path, PlatformPath::Rates);
  EXPECT_EQ(loaded.ratesDegPerS, p.ratesDegPerS);
  EXPECT_EQ(loaded.servoLimitDegPerS, 12.5);
  EXPECT_EQ(loaded.view, PlatformView::Four);
  EXPECT_EQ(loaded.duration, 33.0);
  EXPECT_EQ(loaded.time, 7.25);
}

TEST(PlatformState, BadValuesAreNamed) {
  EXPECT_NE(errorOf(R"({"path": "loop"})").find("valid: pitch-over, barrel-roll, tumble, rates"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"view": "two"})").find("valid: three, four"), std::string::npos);
  EXPECT_NE(errorOf(R"({"rates": [0, 100, 0]})").find("±90 °/s"), std::string::npos);
  EXPECT_NE(errorOf(R"({"rates": [0, 1]})").find("array of 3"), std::string::npos);
  EXPECT_NE(errorOf(R"({"servo_limit": 0.5})").find("platform.servo_limit"), std::string::npos);
  EXPECT_NE(errorOf(R"({"duration": 200})").find("platform.duration"), std::string::npos);
  EXPECT_NE(errorOf(R"({"time": 19})").find("platform.time"), std::string::npos);
  EXPECT_NE(errorOf(R"({"gain": 1})").find("unknown key 'gain'"), std::string::npos);
}

TEST(PlatformRun, TheFrameAtTimeTIsAFreshRunToT) {
  AppState s = preset("platform-pitch-over");
  for (double t : {0.0, 0.37, 8.0, 9.1, 18.0}) {
    s.section<PlatformState>().time = t;
    const PlatformSample shown = modelOf(s).now();
    PlatformSimulation fresh(settingsOf(s.section<PlatformState>()));
    while (fresh.sample().t < t - 1e-9) fresh.step();
    EXPECT_EQ(shown.step, fresh.sample().step) << t;
    EXPECT_EQ(shown.q.toVector(), fresh.sample().q.toVector()) << t;
    EXPECT_EQ(shown.three, fresh.sample().three) << t;
    EXPECT_EQ(shown.four, fresh.sample().four) << t;
  }
}

TEST(PlatformRun, ScrubbingOrSwitchingThePlatformKeepsTheRun) {
  AppState s = preset("platform-pitch-over");
  const std::shared_ptr<const PlatformRun> first = lab().runOf(s.section<PlatformState>());
  s.section<PlatformState>().time = 3.0;
  s.section<PlatformState>().view = PlatformView::Four;
  EXPECT_EQ(lab().runOf(s.section<PlatformState>()), first);
  s.section<PlatformState>().servoLimitDegPerS = 10.0;
  EXPECT_NE(lab().runOf(s.section<PlatformState>()), first);
}

TEST(PlatformPresets, PitchOverHasTheThreeGimbalsInLampAndTheFourCalm) {
  const AppState s = preset("platform-pitch-over");
  const PlatformModel m = modelOf(s);
  const PlatformRun& run = *m.run;
  EXPECT_GT(run.middleDeg[m.index], kLampDeg);
  EXPECT_LT(run.middleDeg[m.index], kCoarseAlignDeg);
  // Over the whole run the three gimbals need over 300°/s; the four, no more than the outer
  // roll's limit, with the inner roll within 6° of its null.
  EXPECT_GT(run.largestThreeRateDeg.back(), 300.0);
  EXPECT_LE(run.largestFourRateDeg.back(), s.section<PlatformState>().servoLimitDegPerS + 1.0);
  for (double ir : run.fourDeg[2]) ASSERT_LT(std::abs(ir), 6.0);
}

TEST(PlatformPresets, LockHasTheThreeGimbalsAtNinetyDegrees) {
  const PlatformModel m = modelOf(preset("platform-lock"));
  EXPECT_TRUE(m.now().threeLocked);
  EXPECT_NEAR(m.run->middleDeg[m.index], 90.0, 1e-9);
  EXPECT_FALSE(m.now().threeRates.has_value());
  EXPECT_TRUE(m.now().fourRates.has_value());
}

const scene::LineBatch* firstAxle(const scene::Scene& s) {
  for (const scene::LineBatch& b : s.lines) {
    if (b.tag == kTagAxle) return &b;
  }
  return nullptr;
}

TEST(PlatformScene, AtLockTheOuterAxleLinesUpWithTheAzimuthAxleInMagenta) {
  AppState s = preset("platform-lock");
  const scene::Scene locked = lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9));
  std::vector<Eigen::Vector3f> magenta;
  for (const scene::LineBatch& b : locked.lines) {
    if (b.tag == kTagAxle && b.vertices[0].color.head<3>().isApprox(scene::kLockHighlight)) {
      magenta.push_back((b.vertices[1].position - b.vertices[0].position).normalized());
    }
  }
  ASSERT_EQ(magenta.size(), 2u);
  EXPECT_GT(std::abs(magenta[0].dot(magenta[1])), 1.0f - 1e-6f);
  s.section<PlatformState>().time = 8.0;  // off lock: no magenta
  const scene::Scene regular = lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9));
  for (const scene::LineBatch& b : regular.lines) {
    if (b.tag == kTagAxle) {
      EXPECT_FALSE(b.vertices[0].color.head<3>().isApprox(scene::kLockHighlight));
    }
  }
}

TEST(PlatformScene, TheClusterStaysFixedAndTheRingsMoveWithTime) {
  AppState s = preset("platform-pitch-over");
  s.section<PlatformState>().view = PlatformView::Four;
  const auto axleAt = [&](double t) {
    s.section<PlatformState>().time = t;
    return *firstAxle(lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9)));
  };
  // The innermost axle is the cluster's z at every time; the cluster's box stays unturned.
  for (double t : {0.0, 5.0, 9.0}) {
    const scene::LineBatch a = axleAt(t);
    EXPECT_TRUE((a.vertices[1].position - a.vertices[0].position)
                    .normalized()
                    .isApprox(Eigen::Vector3f::UnitZ(), 1e-6f));
  }
  s.section<PlatformState>().time = 0.0;
  const scene::Scene start = lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9));
  s.section<PlatformState>().time = 9.0;
  const scene::Scene later = lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9));
  EXPECT_TRUE(start.meshes.front().model.isIdentity());
  EXPECT_TRUE(later.meshes.front().model.isIdentity());
  EXPECT_FALSE(start.meshes[2].model.isApprox(later.meshes[2].model, 1e-3f));
  EXPECT_EQ(start.meshes.size(), 5u);  // cluster, three rings, the vehicle
  s.section<PlatformState>().view = PlatformView::Three;
  EXPECT_EQ(lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9)).meshes.size(), 4u);
}

// Sets up the lesson step with this title, as the lessons panel does.
AppState setUpStep(const std::string& title) {
  const AppState s = test::lessonStepState(title);
  EXPECT_EQ(s.lab, "platform") << title;
  return s;
}

TEST(PlatformLessons, ASlowOuterRollLetsTheInnerRollDriftAndAFastOneHoldsIt) {
  AppState s = setUpStep("A slow outer roll");
  EXPECT_EQ(s.section<PlatformState>().path, PlatformPath::BarrelRoll);
  const auto largestInnerRoll = [](const PlatformRun& run) {
    double largest = 0.0;
    for (double v : run.fourDeg[2]) largest = std::max(largest, std::abs(v));
    return largest;
  };
  EXPECT_GT(largestInnerRoll(*lab().runOf(s.section<PlatformState>())), 15.0);
  s.section<PlatformState>().servoLimitDegPerS = 360.0;
  EXPECT_LT(largestInnerRoll(*lab().runOf(s.section<PlatformState>())), 1.0);
}

TEST(PlatformPlay, RunsTheTimeAtWallClockSpeedAndStopsAtTheEnd) {
  PlatformLab player;
  AppState s = preset("platform-pitch-over");
  s.section<PlatformState>().time = 0.0;
  player.setPlaying(s, true);
  player.step(s, 2.5, {});
  EXPECT_EQ(s.section<PlatformState>().time, 2.5);
  player.step(s, 100.0, {});
  EXPECT_EQ(s.section<PlatformState>().time, s.section<PlatformState>().duration);
  EXPECT_FALSE(player.playing());
}

}  // namespace
}  // namespace gimbal::labs::platform
