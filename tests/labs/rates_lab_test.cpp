// The rates lab: its cached run against the core, its presets' lessons, its state section,
// its play, and what its scene draws. No GL.
#include "labs/rates/rates_lab.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "labs/rates/rates_scene.hpp"
#include "labs/rates/rates_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "scene/euler_gimbal.hpp"
#include "state/presets.hpp"
#include "state_error.hpp"

namespace gimbal::labs::rates {
namespace {

AppState preset(const char* name) { return labs::stateFromJson(presetJson(name), AppState{}); }

std::string errorOf(const std::string& section) { return test::stateErrorOf("rates", section); }

void expectSameBits(const RateSample& a, const RateSample& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.reference.toVector(), b.reference.toVector());
  EXPECT_EQ(a.rk4.toVector(), b.rk4.toVector());
  EXPECT_EQ(a.eulerIntegrated, b.eulerIntegrated);
  EXPECT_EQ(a.errEulerDeg, b.errEulerDeg);
}

TEST(RatesRun, TheSampleAtAnyTimeIsTheFreshSimulationToThatStep) {
  for (const char* name : {"rates-near-lock", "rates-regular"}) {
    const RatesState s = preset(name).section<RatesState>();
    const RatesRun run(s);
    for (double t : {0.0, 0.013, 1.0, 2.0, 3.337, 9.99, 10.0}) {
      const RateComparison settings = comparisonOf(s);
      expectSameBits(run.sampleAt(t), simulateRatesTo(settings, stepNearest(settings, t)));
    }
  }
}

TEST(RatesRun, SeriesHoldTheReferenceAndTheLargestRatesOfEachStride) {
  RatesState s = preset("rates-near-lock").section<RatesState>();
  s.stepSeconds = 0.001;  // 10,000 steps: several steps per plot point
  const RatesRun run(s);
  const RatesRun::Series& series = run.series();
  ASSERT_GT(series.t.size(), 100u);
  EXPECT_LE(series.t.size(), 1201u);
  EXPECT_DOUBLE_EQ(series.t.back(), s.duration);
  for (std::size_t i = 0; i < series.t.size(); i += 97) {
    const RateSample x = run.sampleAt(series.t[i]);
    EXPECT_EQ(series.eps[3][i], x.reference.toVector()[3]);
    if (x.referenceRates) {
      EXPECT_GE(series.alphaRate[i], rad2deg(std::abs((*x.referenceRates)[0])));
    }
  }
  // The pass near lock at t = 1 s: |α̇| peaks there, far above its value at the start.
  const auto peak = std::max_element(series.alphaRate.begin(), series.alphaRate.end());
  EXPECT_NEAR(series.t[static_cast<std::size_t>(peak - series.alphaRate.begin())], 1.0, 0.01);
  EXPECT_GT(*peak, 1000.0 * std::max(series.alphaRate.front(), 1e-3));
  ASSERT_FALSE(run.nearLock().empty());
  EXPECT_LT(run.nearLock().front().from, 1.0);
  EXPECT_GT(run.nearLock().front().to, 1.0);
}

TEST(RatesLab, NearLockTheEulerIntegrationGoesWrongAndFarFromLockAllThreeAgree) {
  const RatesLab lab;
  const AppState near = preset("rates-near-lock");
  const RateSample after =
      lab.runOf(near.section<RatesState>())->sampleAt(near.section<RatesState>().time);
  EXPECT_GT(near.section<RatesState>().time, 1.0);  // shown after the pass at t = 1 s
  EXPECT_GT(after.errEulerDeg, 2.0);                // a visible drift
  EXPECT_LT(after.errRk4Deg, 1e-6);
  const RateSample before = lab.runOf(near.section<RatesState>())->sampleAt(0.5);
  EXPECT_LT(before.errEulerDeg, 1e-3);

  const AppState regular = preset("rates-regular");
  const RateSample r =
      lab.runOf(regular.section<RatesState>())->sampleAt(regular.section<RatesState>().time);
  EXPECT_LT(r.errEulerDeg, 1e-6);
  EXPECT_LT(r.errRk4Deg, 1e-6);
  EXPECT_TRUE(lab.runOf(regular.section<RatesState>())->nearLock().empty());
}

TEST(RatesLab, GhostsAppearOnlyWhereAnIntegrationHasDriftedVisibly) {
  const Lab& lab = registry().of("rates");
  const auto tags = [&](const AppState& s) {
    std::vector<std::string> found;
    for (const scene::LineBatch& b : lab.view(s)->scene(lab.cameraFor(s, 16.0f / 9)).lines) {
      if (b.tag == kTagGhostEuler || b.tag == kTagGhostRk4) found.push_back(b.tag);
    }
    return found;
  };
  EXPECT_EQ(tags(preset("rates-near-lock")), std::vector<std::string>{kTagGhostEuler});
  EXPECT_TRUE(tags(preset("rates-regular")).empty());
  AppState early = preset("rates-near-lock");
  early.section<RatesState>().time = 0.5;
  EXPECT_TRUE(tags(early).empty());
}

TEST(RatesLab, TheNoseTrailEndsAtTheReferencesNose) {
  const Lab& lab = registry().of("rates");
  const AppState s = preset("rates-regular");
  const scene::Scene scene = lab.view(s)->scene(lab.cameraFor(s, 16.0f / 9));
  const auto trail = std::find_if(scene.lines.begin(), scene.lines.end(),
                                  [](const scene::LineBatch& b) { return b.tag == kTagNoseTrail; });
  ASSERT_NE(trail, scene.lines.end());
  ASSERT_GE(trail->vertices.size(), 2u);
  const RateSample x = RatesRun(s.section<RatesState>()).sampleAt(s.section<RatesState>().time);
  const Eigen::Vector3f end = trail->vertices.back().position - scene::kGimbalCenter;
  EXPECT_GT(end.normalized().dot(x.reference.toActive().col(0).cast<float>()), 0.99999f);
}

TEST(RatesLab, PlayRunsTheTimeAtItsSpeedAndStopsAtTheEnd) {
  RatesLab lab;
  AppState s = preset("rates-regular");
  s.section<RatesState>().time = 1.0;
  s.section<RatesState>().speed = 2.0;
  lab.setPlaying(s, true);
  lab.step(s, 0.5, {});
  EXPECT_DOUBLE_EQ(s.section<RatesState>().time, 2.0);
  lab.step(s, 100.0, {});
  EXPECT_EQ(s.section<RatesState>().time, s.section<RatesState>().duration);
  EXPECT_FALSE(lab.playing());
  lab.setPlaying(s, true);  // at the end, play starts the run again
  EXPECT_EQ(s.section<RatesState>().time, 0.0);
}

TEST(RatesLab, BadValuesInTheSectionAreNamed) {
  EXPECT_NE(errorOf(R"({"step": 0})").find("rates.step"), std::string::npos);
  EXPECT_NE(errorOf(R"({"step": 0.2})").find("rates.step"), std::string::npos);
  EXPECT_NE(errorOf(R"({"duration": 0})").find("rates.duration"), std::string::npos);
  EXPECT_NE(errorOf(R"({"duration": 120, "step": 0.0005})").find("rates.step"), std::string::npos);
  EXPECT_NE(errorOf(R"({"time": 11})").find("rates.time"), std::string::npos);
  EXPECT_NE(errorOf(R"({"omega": [0, 1000, 0]})").find("±360"), std::string::npos);
  EXPECT_NE(errorOf(R"({"omega": [0, 1]})").find("array of 3"), std::string::npos);
  EXPECT_NE(errorOf(R"({"sequence": "ZZX"})").find("valid: XYZ"), std::string::npos);
  EXPECT_NE(errorOf(R"({"speed": 50})").find("rates.speed"), std::string::npos);
  EXPECT_NE(errorOf(R"({"spin": 1})").find("unknown key 'spin'"), std::string::npos);
}

}  // namespace
}  // namespace gimbal::labs::rates
