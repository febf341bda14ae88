// The interpolation lab without GL: its state section, its kept run and the attitudes it
// shows against the core, the lessons' numbers from the live paths, its play, and what its
// scene draws (slerp's trails are circles about its axis, the Euler path's are not).
#include "labs/interpolate/interpolate_lab.hpp"

#include <gtest/gtest.h>

#include "labs/interpolate/interpolate_scene.hpp"
#include "labs/interpolate/interpolate_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "lesson_step.hpp"
#include "state/presets.hpp"
#include "state_error.hpp"

namespace gimbal::labs::interpolate {
namespace {

const InterpolateLab& lab() {
  return dynamic_cast<const InterpolateLab&>(registry().of("interpolate"));
}

AppState preset(const char* name) { return labs::stateFromJson(presetJson(name), AppState{}); }

// A copy: the view, often a temporary, owns the model it refers to.
InterpolateModel modelOf(const LabView& view) { return InterpolateView::of(view); }

scene::Scene sceneOf(const AppState& s) {
  return lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9));
}

const scene::LineBatch* batchTagged(const scene::Scene& s, const std::string& tag) {
  for (const scene::LineBatch& b : s.lines) {
    if (b.tag == tag) return &b;
  }
  return nullptr;
}

std::string errorOf(const std::string& section) {
  return test::stateErrorOf("interpolate", section);
}

TEST(InterpolateState, EveryFieldRoundTripsThroughTheStateFile) {
  AppState s;
  s.lab = "interpolate";
  InterpolateState& i = s.section<InterpolateState>();
  i.sequence = *EulerSequence::parse("zxz");
  i.fromDeg = {1.5, -2.5, 370.0};
  i.toDeg = {-100.0, 45.25, 0.0};
  i.shortWay = false;
  i.show = InterpolationShow::Nlerp;
  i.duration = 7.5;
  i.time = 3.25;
  const InterpolateState loaded =
      labs::stateFromJson(labs::stateToJson(s), AppState{}).section<InterpolateState>();
  EXPECT_EQ(loaded.sequence.name(), "zxz");
  EXPECT_EQ(loaded.fromDeg, i.fromDeg);
  EXPECT_EQ(loaded.toDeg, i.toDeg);
  EXPECT_FALSE(loaded.shortWay);
  EXPECT_EQ(loaded.show, InterpolationShow::Nlerp);
  EXPECT_EQ(loaded.duration, 7.5);
  EXPECT_EQ(loaded.time, 3.25);
}

TEST(InterpolateState, BadValuesAreNamed) {
  EXPECT_NE(errorOf(R"({"from": [0, 1]})").find("interpolate.from must be an array of 3"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"to": [0, 1000, 0]})").find("±720°"), std::string::npos);
  EXPECT_NE(errorOf(R"({"sequence": "XXY"})").find("valid: XYZ"), std::string::npos);
  EXPECT_NE(errorOf(R"({"show": "both"})").find("valid: all, euler, slerp, nlerp"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"duration": 0.1})").find("interpolate.duration"), std::string::npos);
  EXPECT_NE(errorOf(R"({"duration": 61})").find("interpolate.duration"), std::string::npos);
  EXPECT_NE(errorOf(R"({"time": 5})").find("interpolate.time"), std::string::npos);
  EXPECT_NE(errorOf(R"({"short_way": 1})").find("short_way"), std::string::npos);
  EXPECT_NE(errorOf(R"({"speed": 1})").find("unknown key 'speed'"), std::string::npos);
  AppState s;
  s.section<InterpolateState>().fromDeg[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(labs::validateState(s), StateError);
}

TEST(InterpolateRun, ScrubbingOrChangingTheShownPathsKeepsTheRun) {
  AppState s = preset("interpolate-regular");
  const std::unique_ptr<LabView> first = lab().view(s);
  s.section<InterpolateState>().time = 3.0;
  s.section<InterpolateState>().show = InterpolationShow::Euler;
  EXPECT_EQ(modelOf(*lab().view(s)).run, modelOf(*first).run);
  s.section<InterpolateState>().shortWay = false;
  EXPECT_NE(modelOf(*lab().view(s)).run, modelOf(*first).run);
}

TEST(InterpolateRun, TheAttitudesShownAreTheCoresAtSEqualsTOverTheDuration) {
  AppState s = preset("interpolate-near-lock");
  for (double t : {0.0, 0.7, 2.0, 4.0}) {
    s.section<InterpolateState>().time = t;
    const InterpolateModel& m = modelOf(*lab().view(s));
    for (Interpolation method : kInterpolations) {
      const EulerParams core =
          gimbal::interpolate(method, endsOf(s.section<InterpolateState>()), t / 4.0);
      EXPECT_EQ(m.at(method).toVector(), core.toVector()) << t;
    }
  }
}

TEST(InterpolateRun, ThePresetsShowWhatTheReadmeSays) {
  // interpolate-near-lock: 22° apart, the Euler angles turn the body through 340°.
  const auto nearLockRun = modelOf(*lab().view(preset("interpolate-near-lock"))).run;
  const InterpolationRun& nearLock = *nearLockRun;
  EXPECT_LT(nearLock.shortestDeg(), 25.0);
  EXPECT_GT(nearLock.path(Interpolation::EulerLinear).lengthDeg.value(), 300.0);
  // Slerp turns at its mean rate throughout; nlerp along the same arc, not quite evenly.
  const PathSeries& slerp = nearLock.path(Interpolation::Slerp);
  EXPECT_NEAR(slerp.maxSpeedDeg, slerp.meanSpeedDeg, 1e-9);
  EXPECT_NEAR(slerp.lengthDeg.value(), nearLock.shortestDeg(), 1e-9);
  // interpolate-regular: far from lock all three are close in length.
  const auto regularRun = modelOf(*lab().view(preset("interpolate-regular"))).run;
  const InterpolationRun& regular = *regularRun;
  EXPECT_LT(regular.path(Interpolation::EulerLinear).lengthDeg.value(),
            1.1 * regular.shortestDeg());
  EXPECT_GT(regular.path(Interpolation::EulerLinear).lengthDeg.value(), regular.shortestDeg());
  const PathSeries& nlerp = regular.path(Interpolation::Nlerp);
  EXPECT_GT(nlerp.maxSpeedDeg, 1.01 * nlerp.meanSpeedDeg);
}

// The angle of each point of a trail from the slerp axis.
std::vector<double> anglesFromAxis(const scene::LineBatch& trail, const Eigen::Vector3f& axis) {
  std::vector<double> angles;
  for (const scene::LineVertex& v : trail.vertices) {
    angles.push_back(std::acos(std::clamp(v.position.normalized().dot(axis), -1.0f, 1.0f)));
  }
  return angles;
}

TEST(InterpolateScene, SlerpsTrailsAreCirclesAboutItsAxisAndTheEulerTrailsAreNot) {
  AppState s = preset("interpolate-near-lock");
  s.section<InterpolateState>().time = 4.0;
  const scene::Scene scene = sceneOf(s);
  const scene::LineBatch* axisLine = batchTagged(scene, kTagSlerpAxis);
  ASSERT_NE(axisLine, nullptr);
  const Eigen::Vector3f axis =
      (axisLine->vertices[1].position - axisLine->vertices[0].position).normalized();
  for (const char* point : {"nose", "panel"}) {
    const scene::LineBatch* slerp = batchTagged(scene, trailTag(point, Interpolation::Slerp));
    const scene::LineBatch* euler = batchTagged(scene, trailTag(point, Interpolation::EulerLinear));
    ASSERT_NE(slerp, nullptr);
    ASSERT_NE(euler, nullptr);
    const std::vector<double> round = anglesFromAxis(*slerp, axis);
    const auto [lo, hi] = std::minmax_element(round.begin(), round.end());
    EXPECT_LT(*hi - *lo, 1e-5) << point;
    const std::vector<double> wander = anglesFromAxis(*euler, axis);
    const auto [elo, ehi] = std::minmax_element(wander.begin(), wander.end());
    EXPECT_GT(*ehi - *elo, 0.05) << point;
  }
}

TEST(InterpolateScene, TheTrailsGrowWithTimeAndEndAtTheNoseNow) {
  AppState s = preset("interpolate-regular");
  s.section<InterpolateState>().time = 1.0;
  const std::size_t early = batchTagged(sceneOf(s), "nose-euler")->vertices.size();
  s.section<InterpolateState>().time = 3.0;
  const scene::Scene later = sceneOf(s);
  const scene::LineBatch* nose = batchTagged(later, "nose-euler");
  EXPECT_GT(nose->vertices.size(), early);
  const EulerParams now = gimbal::interpolate(Interpolation::EulerLinear,
                                              endsOf(s.section<InterpolateState>()), 3.0 / 4.0);
  EXPECT_TRUE(nose->vertices.back().position.isApprox(
      kTrailRadius * now.toActive().col(0).cast<float>(), 1e-5f));
}

TEST(InterpolateScene, OnePathAtATimeDrawsOnlyItsBodyAndTrails) {
  AppState s = preset("interpolate-regular");
  s.section<InterpolateState>().show = InterpolationShow::Euler;
  const scene::Scene scene = sceneOf(s);
  EXPECT_NE(batchTagged(scene, "nose-euler"), nullptr);
  EXPECT_EQ(batchTagged(scene, "nose-slerp"), nullptr);
  EXPECT_EQ(batchTagged(scene, kTagSlerpAxis), nullptr);
  EXPECT_EQ(scene.meshes.size(), 2u);  // the body and the sphere
  s.section<InterpolateState>().show = InterpolationShow::All;
  EXPECT_EQ(sceneOf(s).meshes.size(), 4u);  // three bodies and the sphere
}

// Sets up the lesson step with this title, as the lessons panel does.
AppState setUpStep(const std::string& title) {
  const AppState s = test::lessonStepState(title);
  EXPECT_EQ(s.lab, "interpolate") << title;
  return s;
}

TEST(InterpolateLessons, TheLongWayRoundIs340DegreesAndTheFlipMakesIt20) {
  AppState s = setUpStep("The long way round");
  const auto kept = modelOf(*lab().view(s)).run;
  const InterpolationRun& run = *kept;
  EXPECT_LT(run.endsDot(), 0.0);
  EXPECT_NEAR(run.path(Interpolation::Slerp).lengthDeg.value(), 340.0, 1e-6);
  // The angle still to go rises to 180° (within a sample's turn) before it falls.
  const std::vector<double>& toGo = run.path(Interpolation::Slerp).toGoDeg;
  EXPECT_GT(*std::max_element(toGo.begin(), toGo.end()), 179.0);
  EXPECT_NEAR(toGo.front(), 20.0, 1e-9);
  s.section<InterpolateState>().shortWay = true;
  EXPECT_NEAR(modelOf(*lab().view(s)).run->path(Interpolation::Slerp).lengthDeg.value(), 20.0,
              1e-6);
}

TEST(InterpolatePlay, RunsTheTimeAtWallClockSpeedAndStopsAtB) {
  InterpolateLab player;
  AppState s = preset("interpolate-regular");
  s.section<InterpolateState>().time = 0.0;
  player.setPlaying(s, true);
  player.step(s, 1.5, {});
  EXPECT_EQ(s.section<InterpolateState>().time, 1.5);
  player.step(s, 10.0, {});
  EXPECT_EQ(s.section<InterpolateState>().time, s.section<InterpolateState>().duration);
  EXPECT_FALSE(player.playing());
}

}  // namespace
}  // namespace gimbal::labs::interpolate
