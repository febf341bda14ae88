// `gimbal-lab snapshot` as a real process: bad input, determinism, backends, sweeps, and
// pixels that must follow the math.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "image_compare.hpp"
#include "run_command.hpp"
#include "snapshot_fixture.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::RgbaImage;

class Snapshot : public test::SnapshotFixture {
 protected:
  Snapshot() : SnapshotFixture("snapshot") {}

  // A small --no-ui render, for the tests that only need the scene's pixels.
  RgbaImage render(std::vector<std::string> args, const std::string& name) const {
    const std::string out = path(name);
    args.insert(args.end(), {"--width", "480", "--height", "270", "-o", out});
    const CommandResult r = snapshot(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return test::loadPng(out);
  }

  std::size_t filesInDir() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
};

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Pixels within `tolerance` of an 8-bit colour, per channel.
std::size_t countColour(const RgbaImage& image, int r, int g, int b, int tolerance) {
  std::size_t n = 0;
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
    n += std::abs(image.rgba[p] - r) <= tolerance && std::abs(image.rgba[p + 1] - g) <= tolerance &&
         std::abs(image.rgba[p + 2] - b) <= tolerance;
  }
  return n;
}

TEST_F(Snapshot, TwoRendersAreByteIdentical) {
  ASSERT_EQ(snapshot({"--preset", "gunner-80", "-o", path("a.png")}).exitCode, 0);
  ASSERT_EQ(snapshot({"--preset", "gunner-80", "-o", path("b.png")}).exitCode, 0);
  EXPECT_EQ(fileBytes(path("a.png")), fileBytes(path("b.png")));
}

TEST_F(Snapshot, OsMesaAndEglGiveTheSameImage) {
  const RgbaImage osmesa = render({"--preset", "gimbal-zyx-lock", "--backend", "osmesa"}, "o.png");
  const RgbaImage egl = render({"--preset", "gimbal-zyx-lock", "--backend", "egl"}, "e.png");
  const test::ImageDifference d = test::compareImages(osmesa, egl);
  ASSERT_TRUE(d.sameSize);
  EXPECT_EQ(d.pixelsDiffering, 0u) << "max " << d.maxChannel;
}

TEST_F(Snapshot, TheGunMovesWithTheElevation) {
  const RgbaImage low = render({"--preset", "gunner-25", "--no-ui"}, "low.png");
  const RgbaImage high =
      render({"--preset", "gunner-25", "--no-ui", "--elevation", "60"}, "hi.png");
  EXPECT_GT(test::compareImages(low, high).pixelsDiffering, 500u);
  // The same elevation again changes nothing: the difference is the elevation's.
  const RgbaImage again = render({"--preset", "gunner-25", "--no-ui"}, "again.png");
  EXPECT_EQ(test::compareImages(low, again).pixelsDiffering, 0u);
}

TEST_F(Snapshot, PanelsAreInTheImageUnlessNoUi) {
  const RgbaImage ui = render({"--preset", "gunner-90"}, "ui.png");
  const RgbaImage bare = render({"--preset", "gunner-90", "--no-ui"}, "bare.png");
  EXPECT_GT(test::compareImages(ui, bare).pixelsDiffering, 2000u);
}

TEST_F(Snapshot, TheLockHighlightAppearsOnlyAtLock) {
  // scene::kLockHighlight is (1.0, 0.10, 0.90); lit and antialiased it stays near
  // magenta, a colour nothing else in the gimbal scene uses.
  const auto highlight = [](const RgbaImage& im) { return countColour(im, 255, 26, 230, 40); };
  const RgbaImage locked = render({"--preset", "gimbal-zyx-lock", "--no-ui"}, "lock.png");
  const RgbaImage free = render({"--preset", "gimbal-zyx", "--no-ui"}, "free.png");
  EXPECT_GT(highlight(locked), 200u);
  EXPECT_EQ(highlight(free), 0u);
  // Moving β just off 90° releases the lock, and the highlight goes.
  const RgbaImage near = render(
      {"--preset", "gimbal-zyx-lock", "--no-ui", "--euler", "ZYX", "40", "89", "15"}, "near.png");
  EXPECT_EQ(highlight(near), 0u);
}

TEST_F(Snapshot, TheHighContrastThemeDarkensTheSkyAndBoxesTheLabels) {
  const RgbaImage normal = render({"--preset", "gunner-80"}, "normal.png");
  const RgbaImage dark = render({"--preset", "gunner-80", "--high-contrast"}, "dark.png");
  // The sky in the scene's top-right corner: light blue, then near black.
  const auto luminance = [](const RgbaImage& im) {
    const std::size_t p = (static_cast<std::size_t>(5) * im.width + im.width - 5) * 4;
    return im.rgba[p] + im.rgba[p + 1] + im.rgba[p + 2];
  };
  EXPECT_GT(luminance(normal), 450);
  EXPECT_LT(luminance(dark), 120);
  // The labels' boxes are pure black, which nothing in the normal scene is (right of the
  // sidebar, which takes 42% of a small image).
  const auto blackInScene = [](const RgbaImage& im) {
    std::size_t n = 0;
    for (int y = 0; y < im.height; ++y) {
      for (int x = im.width / 2; x < im.width; ++x) {
        const std::uint8_t* p = &im.rgba[(static_cast<std::size_t>(y) * im.width + x) * 4];
        n += p[0] == 0 && p[1] == 0 && p[2] == 0;
      }
    }
    return n;
  };
  EXPECT_EQ(blackInScene(normal), 0u);
  EXPECT_GT(blackInScene(dark), 500u);
}

TEST_F(Snapshot, FlagsOverrideThePreset) {
  const RgbaImage preset = render({"--preset", "gimbal-zyx", "--no-ui"}, "p.png");
  const RgbaImage changed =
      render({"--preset", "gimbal-zyx", "--no-ui", "--euler", "ZXZ", "10", "50", "20"}, "c.png");
  EXPECT_GT(test::compareImages(preset, changed).pixelsDiffering, 1000u);
}

TEST_F(Snapshot, SweepWritesANumberedSeries) {
  const std::string out = path("frames");
  const CommandResult r = snapshot({"--preset", "gunner-25", "--no-ui", "--width", "64", "--height",
                                    "36", "--sweep", "elevation:0:90:30", "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* name :
       {"frame-0000.png", "frame-0001.png", "frame-0002.png", "frame-0003.png"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / name)) << name;
  }
  EXPECT_FALSE(fs::exists(fs::path(out) / "frame-0004.png"));
}

TEST_F(Snapshot, TheRatesLabFollowsItsTimeAndASweepOfItIsTheSingleFrames) {
  const std::string out = path("motion");
  const CommandResult r = snapshot({"--preset", "rates-near-lock", "--width", "480", "--height",
                                    "270", "--sweep", "time:0:2:1", "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const RgbaImage start = test::loadPng((fs::path(out) / "frame-0000.png").string());
  const RgbaImage end = test::loadPng((fs::path(out) / "frame-0002.png").string());
  // The body, its rings, its trail and the panel's numbers all move with the time.
  EXPECT_GT(test::compareImages(start, end).pixelsDiffering, 2000u);
  // The preset's own time is 2 s: its snapshot is the sweep's last frame, pixel for pixel.
  const RgbaImage single = render({"--preset", "rates-near-lock"}, "single.png");
  EXPECT_EQ(test::compareImages(single, end).pixelsDiffering, 0u);
}

TEST_F(Snapshot, TheControlSceneChangesWithTimeAndASweepFrameIsAFreshRun) {
  // One process renders t = 0 and t = 10 s from the lab's kept run.
  const std::string out = path("run");
  const CommandResult r = snapshot({"--preset", "control-unwinding", "--no-ui", "--width", "480",
                                    "--height", "270", "--sweep", "time:0:10:10", "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const RgbaImage start = test::loadPng((fs::path(out) / "frame-0000.png").string());
  const RgbaImage later = test::loadPng((fs::path(out) / "frame-0001.png").string());
  EXPECT_GT(test::compareImages(start, later).pixelsDiffering, 2000u);
  // Another process simulates t = 10 s from scratch (the preset's settings are the
  // defaults): the same pixels.
  std::ofstream(path("t10.json")) << R"({"scene": "control", "control": {"t": 10}})";
  const RgbaImage fresh = render({"--state", path("t10.json"), "--no-ui"}, "fresh.png");
  EXPECT_EQ(test::compareImages(later, fresh).pixelsDiffering, 0u);
}

// Issue 13, item 7: 4.9 + 23·3.7 is 90.00000000000001, which the elevation's range refused;
// the last frame is now TO exactly (as for the issue's -89.8:90:0.1, 1,799 frames).
TEST_F(Snapshot, SweepEndsExactlyAtTo) {
  const std::string out = path("frames");
  const CommandResult r = snapshot({"--preset", "gunner-25", "--no-ui", "--width", "32", "--height",
                                    "18", "--sweep", "elevation:4.9:90:3.7", "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 24 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("elevation 4.9000000 .. 90.0000000"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(fs::path(out) / "frame-0023.png"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "frame-0024.png"));
  // Downwards to the nadir as well.
  const CommandResult down =
      snapshot({"--preset", "gunner-25", "--no-ui", "--width", "32", "--height", "18", "--sweep",
                "elevation:-4.9:-90:-3.7", "-o", path("down")});
  ASSERT_EQ(down.exitCode, 0) << down.err;
  EXPECT_NE(down.out.find("wrote 24 frames"), std::string::npos) << down.out;
}

TEST_F(Snapshot, TheInterpolationLabFollowsItsTime) {
  const std::string out = path("paths");
  const CommandResult r = snapshot({"--preset", "interpolate-near-lock", "--no-ui", "--width",
                                    "480", "--height", "270", "--sweep", "time:0:2:2", "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const RgbaImage start = test::loadPng((fs::path(out) / "frame-0000.png").string());
  const RgbaImage half = test::loadPng((fs::path(out) / "frame-0001.png").string());
  // Half way the Euler path has spun the body round and drawn its trails.
  EXPECT_GT(test::compareImages(start, half).pixelsDiffering, 2000u);
  // The preset's own time is 2 s: its snapshot is the sweep's last frame, pixel for pixel.
  const RgbaImage single = render({"--preset", "interpolate-near-lock", "--no-ui"}, "single.png");
  EXPECT_EQ(test::compareImages(single, half).pixelsDiffering, 0u);
}

TEST_F(Snapshot, ThePlatformsRingsMoveWithTimeAndASweepFrameIsAFreshRun) {
  const std::string out = path("platform");
  const CommandResult r = snapshot({"--preset", "platform-pitch-over", "--no-ui", "--width", "480",
                                    "--height", "270", "--sweep", "time:0:8:8", "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const RgbaImage start = test::loadPng((fs::path(out) / "frame-0000.png").string());
  const RgbaImage later = test::loadPng((fs::path(out) / "frame-0001.png").string());
  EXPECT_GT(test::compareImages(start, later).pixelsDiffering, 2000u);
  const RgbaImage single = render({"--preset", "platform-pitch-over", "--no-ui"}, "single.png");
  EXPECT_EQ(test::compareImages(single, later).pixelsDiffering, 0u);
}

TEST_F(Snapshot, AStateFileWithThePresetsValuesGivesThePresetsImage) {
  std::ofstream(path("s.json")) << R"({"scene": "gunner", "gunner": {"azimuth": 135,
      "elevation": 80, "target": {"show": true, "azimuth": 135, "elevation": 80}}})";
  const RgbaImage fromState = render({"--state", path("s.json"), "--no-ui"}, "s.png");
  const RgbaImage fromPreset = render({"--preset", "gunner-80", "--no-ui"}, "p.png");
  EXPECT_EQ(test::compareImages(fromState, fromPreset).pixelsDiffering, 0u);
  const RgbaImage other =
      render({"--state", path("s.json"), "--no-ui", "--azimuth", "30"}, "o.png");
  EXPECT_GT(test::compareImages(fromState, other).pixelsDiffering, 500u);
}

TEST_F(Snapshot, ListPresets) {
  const CommandResult r = snapshot({"--list-presets"});
  EXPECT_EQ(r.exitCode, 0);
  for (const char* p :
       {"gunner-25", "gunner-80", "gunner-90", "gimbal-zyx", "gimbal-zyx-lock", "gimbal-zxz-lock",
        "control-unwinding", "control-shortest", "interpolate-near-lock", "interpolate-regular"}) {
    EXPECT_NE(r.out.find(std::string(p) + "\n"), std::string::npos) << p;
  }
}

struct BadSnapshot {
  const char* name;
  std::vector<std::string> args;
  const char* messagePart;
  friend void PrintTo(const BadSnapshot& b, std::ostream* os) { *os << b.name; }
};

class SnapshotBadInput : public Snapshot, public ::testing::WithParamInterface<BadSnapshot> {};

TEST_P(SnapshotBadInput, OneLineExit2AndNoFileLeftBehind) {
  std::ofstream(path("corrupt.json"))
      << "{\n  \"scene\": \"gunner\",\n  \"gunner\": {\"elevation\": }\n}\n";
  std::vector<std::string> args = GetParam().args;
  for (auto& a : args) {
    if (a.rfind("DIR/", 0) == 0) a = path(a.substr(4));
  }
  const std::size_t before = filesInDir();
  const CommandResult r = snapshot(args);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(GetParam().messagePart), std::string::npos) << r.err;
  EXPECT_EQ(filesInDir(), before);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SnapshotBadInput,
    ::testing::Values(
        BadSnapshot{"UnknownPreset",
                    {"--preset", "gunner-45", "-o", "DIR/x.png"},
                    "valid: control-shortest, control-unwinding, gimbal-euler-axis, gimbal-steps-extrinsic"},
        BadSnapshot{"UnknownScene", {"--scene", "cockpit", "-o", "DIR/x.png"}, "gunner"},
        BadSnapshot{"ElevationTooHigh", {"--elevation", "90.5", "-o", "DIR/x.png"}, "[-90, 90]"},
        BadSnapshot{"ElevationTooLow", {"--elevation", "-91", "-o", "DIR/x.png"}, "[-90, 90]"},
        BadSnapshot{"WidthTooLarge", {"--width", "8193", "-o", "DIR/x.png"}, "16..8192"},
        BadSnapshot{"HeightTooSmall", {"--height", "15", "-o", "DIR/x.png"}, "16..8192"},
        BadSnapshot{
            "UnwritablePath", {"--preset", "gunner-25", "-o", "DIR/missing/x.png"}, "cannot write"},
        BadSnapshot{
            "CorruptState", {"--state", "DIR/corrupt.json", "-o", "DIR/x.png"}, "line 3, column"},
        BadSnapshot{"MissingState", {"--state", "DIR/none.json", "-o", "DIR/x.png"}, "cannot read"},
        BadSnapshot{
            "UnknownSequence", {"--euler", "ZZX", "1", "2", "3", "-o", "DIR/x.png"}, "valid: XYZ"},
        BadSnapshot{"UnknownBackend",
                    {"--backend", "vulkan", "-o", "DIR/x.png"},
                    "valid: osmesa, egl, auto"},
        BadSnapshot{"BadSweep", {"--sweep", "roll:0:90:10", "-o", "DIR/f"}, "PARAM:FROM:TO:STEP"},
        BadSnapshot{"SweepPastTheZenith",
                    {"--sweep", "elevation:0:120:10", "-o", "DIR/f"},
                    "elevation = 100"},
        BadSnapshot{"SweepPastTheRun",
                    {"--preset", "control-unwinding", "--sweep", "time:0:40:10", "-o", "DIR/f"},
                    "time = 40"},
        BadSnapshot{"NoOutput", {"--preset", "gunner-25"}, "-o"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace gimbal
