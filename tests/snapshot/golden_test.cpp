// Every preset rendered at 1280×720 by `gimbal-lab snapshot`, compared with its golden
// image in screenshots/. `make screenshots` regenerates the goldens on purpose; these
// tests never write them.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "image_compare.hpp"
#include "run_command.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;

struct Golden {
  const char* preset;
  // The largest single channel difference and the mean one that still pass.
  int maxThreshold;
  double meanThreshold;
  friend void PrintTo(const Golden& g, std::ostream* os) { *os << g.preset; }
};

// llvmpipe is deterministic, so on the Mesa the goldens were made with (Debian 12's
// 22.3.6) every image matches to the byte. The thresholds leave room for what another
// Mesa build may change without changing the picture: the coverage of a few antialiased
// edge pixels and the rounding of the lighting. A moved gun, a missing panel or another
// highlight colour changes thousands of pixels by far more, so the mean catches it.
const Golden kGoldens[] = {
    // Many thin line ribbons (sky grid, ellipse): edge coverage may move on all of them.
    {"gunner-25", 96, 0.30},
    {"gunner-80", 96, 0.30},
    {"gunner-90", 96, 0.30},
    // Large lit tori: mostly smooth shading, fewer edges than the sky grid.
    {"gimbal-zyx", 96, 0.25},
    {"gimbal-zyx-lock", 96, 0.25},
    {"gimbal-zxz-lock", 96, 0.25},
    // The step-through after two turns: the same tori with thin triads, axes and an arc
    // drawn on top, and two 4×4 tables of text in the panel.
    {"gimbal-steps-two", 96, 0.30},
    {"gimbal-steps-lock", 96, 0.30},
    {"gimbal-steps-extrinsic", 96, 0.30},
    // The tori with Euler's axis and its arc, thin white lines, over them.
    {"gimbal-euler-axis", 96, 0.30},
    // The gimbal's tori again, with plots: many thin polylines whose edges may move.
    {"rates-near-lock", 96, 0.30},
    {"rates-regular", 96, 0.30},
    // The spacecraft, translucent ghosts (blending may round differently) and thin paths
    // and dashes; most of the picture is the panels' text and plots, which do not move.
    {"control-unwinding", 96, 0.30},
    {"control-shortest", 96, 0.30},
    // The spacecraft and its translucent ghosts inside a translucent sphere (blending may
    // round differently), thin trails on it; the rest is the panels' text and plots.
    {"interpolate-near-lock", 96, 0.30},
    {"interpolate-regular", 96, 0.30},
    // Lit tori and the cluster's box inside a large translucent spacecraft; the rest is the
    // panels' text and five small plots.
    {"platform-lock", 96, 0.30},
    {"platform-pitch-over", 96, 0.30},
};

class GoldenImage : public ::testing::TestWithParam<Golden> {};

TEST_P(GoldenImage, MatchesScreenshot) {
  const Golden& g = GetParam();
  const fs::path out = fs::path(GOLDEN_OUTPUT_DIR);
  fs::create_directories(out);
  const std::string actualPath = (out / (std::string(g.preset) + ".actual.png")).string();
  const std::string diffPath = (out / (std::string(g.preset) + ".diff.png")).string();
  const std::string goldenPath = std::string(GOLDEN_DIR) + "/" + g.preset + ".png";

  const test::CommandResult r = test::runCommand(
      GIMBAL_LAB_EXE,
      {"snapshot", "--preset", g.preset, "--width", "1280", "--height", "720", "-o", actualPath});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_TRUE(fs::exists(goldenPath)) << goldenPath << " is missing; run `make screenshots`";

  const test::RgbaImage actual = test::loadPng(actualPath);
  const test::RgbaImage golden = test::loadPng(goldenPath);
  const test::ImageDifference d = test::compareImages(actual, golden);
  ASSERT_TRUE(d.sameSize) << actual.width << "x" << actual.height << " vs " << golden.width << "x"
                          << golden.height;
  const bool pass = d.maxChannel <= g.maxThreshold && d.meanChannel <= g.meanThreshold;
  if (!pass) test::writeDiffPng(actual, golden, diffPath);
  EXPECT_TRUE(pass) << g.preset << ": max channel difference " << d.maxChannel << " (limit "
                    << g.maxThreshold << "), mean " << d.meanChannel << " (limit "
                    << g.meanThreshold << "), " << d.pixelsDiffering << " pixels differ\n"
                    << "  actual: " << actualPath << "\n  diff:   " << diffPath
                    << "\n  golden: " << goldenPath;
}

INSTANTIATE_TEST_SUITE_P(Presets, GoldenImage, ::testing::ValuesIn(kGoldens), [](const auto& info) {
  std::string name = info.param.preset;
  for (char& c : name) c = c == '-' ? '_' : c;
  return name;
});

// Every preset the executable lists has a golden, and every golden a preset.
TEST(GoldenImage, EveryPresetIsCovered) {
  const test::CommandResult r = test::runCommand(GIMBAL_LAB_EXE, {"snapshot", "--list-presets"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::set<std::string> golden, listed;
  for (const Golden& g : kGoldens) golden.insert(g.preset);
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) listed.insert(line);
  EXPECT_EQ(listed, golden);
}

}  // namespace
}  // namespace gimbal
