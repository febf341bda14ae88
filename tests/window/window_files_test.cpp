// The window's files: the state saved and loaded back, bad and hostile state files that
// leave the state, bad layout files, a new state file, no home to save in, and the recording
// of the play as an animated GIF.
#include "gif_decode.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/state_file.hpp"
#include "window_fixture.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using namespace test;

// The files tests, run on an X server of their own (CMakeLists.txt).
class WindowX11Files : public WindowX11 {};

// Ctrl+R records one cycle of the gunner's sweep (elevation 0° → 90°, held 1 s, → 0°, held
// 1 s: 8 s at 25 frames a second) beside the screenshots; its frames are what snapshot draws
// of those states, within the GIF's palette.
TEST_F(WindowX11Files, RecordSavesTheSweepsCycleAsAGifOfSnapshots) {
  test::writeText(path("state.json"), gunnerState(40));
  auto app = launch({"--state", path("state.json"), "--width", "640", "--height", "360",
                     "--screenshot-dir", dir_.string()});
  key("ctrl+r");
  waitForLine(*app, "recording 200 frames at 640x360, 25 a second");
  const std::string saved = waitForLine(*app, "saved the animation to ", 120);
  const std::string gif = saved.substr(saved.find(" to ") + 4);
  quit(*app);
  EXPECT_EQ(fs::path(gif).parent_path(), dir_);
  const DecodedGif d = decodeGif(gif);
  EXPECT_EQ(d.width, 640);
  EXPECT_EQ(d.height, 360);
  EXPECT_TRUE(d.loops);
  ASSERT_EQ(d.frames.size(), 200u);
  EXPECT_EQ(d.delays, std::vector<int>(200, 4));
  // Frame 0 is elevation 0°, frame 75 (3 s) the zenith.
  for (const auto& [frame, elevation] : {std::pair{0, 0.0}, std::pair{75, 90.0}}) {
    test::writeText(path("frame.json"), gunnerState(elevation));
    const std::vector<std::string> args{"snapshot", "--state", path("frame.json"),
                                        "--width",  "640",     "--height",
                                        "360",      "-o",      path("frame.png")};
    std::string output;
    ASSERT_EQ(test::run(GIMBAL_LAB_EXE, args, &output), 0) << output;
    EXPECT_GE(psnr(d.frames[frame], test::loadPng(path("frame.png"))), 32.0) << "frame " << frame;
  }
}

TEST_F(WindowX11Files, StateSavedByTheWindowLoadsBackTheSame) {
  const std::string original = R"({
    "scene": "gimbal",
    "gunner": {"azimuth": -40, "elevation": 61,
               "target": {"show": false, "azimuth": 10, "elevation": 33}},
    "gimbal": {"sequence": "zxy", "angles": [12.5, -33, 71], "passive": true},
    "camera": {"eye": [9, -7, 8], "target": [0, 0, 4], "up": [0, 0, 1], "fov": 45},
    "panels": true
  })";
  test::writeText(path("original.json"), original);
  test::writeText(path("work.json"), original);
  auto app = launch({"--state", path("work.json"), "--width", "1280", "--height", "720",
                     "--screenshot-dir", dir_.string()});
  key("ctrl+s");
  waitForLine(*app, "saved the state to");
  const AppState expected = labs::loadStateFile(path("original.json"), AppState{});
  EXPECT_EQ(labs::stateToJson(labs::loadStateFile(path("work.json"), AppState{})),
            labs::stateToJson(expected));

  // Load: another state written to the file replaces the window's state.
  test::writeText(path("work.json"), gunnerState(70));
  key("ctrl+o");
  waitForLine(*app, "loaded the state from");
  const std::string shot = screenshot(*app);
  quit(*app);
  // The gunner keys apply over the window's state, as over the base in snapshot --state.
  const AppState loaded = labs::loadStateFile(path("work.json"), expected);
  labs::saveStateFile(path("loaded.json"), loaded);
  expectSamePixels(shot, snapshot({"--state", path("loaded.json")}, "loaded.png"));
}

TEST_F(WindowX11Files, BadStateFileLeavesTheCurrentStateAndTheFile) {
  test::writeText(path("state.json"), gunnerState(40));
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720",
                     "--screenshot-dir", dir_.string()});
  const std::string corrupt = "{\"scene\": \"gunner\", \"gunner\": {\"elevation\": 7";
  test::writeText(path("state.json"), corrupt);
  key("ctrl+o");
  const std::string message = waitForLine(*app, "could not load the state");
  EXPECT_NE(message.find("line 1"), std::string::npos) << message;
  EXPECT_NE(message.find("kept the current state"), std::string::npos) << message;
  EXPECT_EQ(test::readText(path("state.json")), corrupt);  // nothing overwritten

  fs::remove(path("state.json"));
  key("ctrl+o");
  waitForLine(*app, "No such file");
  EXPECT_FALSE(fs::exists(path("state.json")));

  const std::string shot = screenshot(*app);
  quit(*app);
  test::writeText(path("good.json"), gunnerState(40));
  expectSamePixels(shot, snapshot({"--state", path("good.json")}, "good.png"));
}

// Issue 13, items 2, 3 and 8: Ctrl+O of a file that once killed the window (a stack
// overflow on 100,000 nested arrays), one too large, and one whose message would have
// broken the line: each is a one-line status, the state stays, the window lives on.
TEST_F(WindowX11Files, HostileStateFilesOnCtrlOKeepTheWindowAndItsState) {
  test::writeText(path("state.json"), gunnerState(40));
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720",
                     "--screenshot-dir", dir_.string()});
  test::writeText(path("state.json"), R"({"scene": )" + std::string(100000, '[') + "]}");
  key("ctrl+o");
  EXPECT_NE(waitForLine(*app, "nested deeper than 8 levels").find("kept the current state"),
            std::string::npos);
  test::writeText(path("state.json"), std::string(3 << 20, ' '));
  key("ctrl+o");
  waitForLine(*app, "over the limit of 1048576 bytes");
  test::writeText(path("state.json"), "{\"gunner\": {\"elev\\nation\": 1}}");
  key("ctrl+o");
  waitForLine(*app, "unknown key 'elev\\nation'");
  test::writeText(path("state.json"), R"({"gunner": {"azimuth": 1e999}})");
  key("ctrl+o");
  waitForLine(*app, "number overflow");
  const std::string shot = screenshot(*app);
  quit(*app);
  test::writeText(path("good.json"), gunnerState(40));
  expectSamePixels(shot, snapshot({"--state", path("good.json")}, "good.png"));
}

// Issue 13, item 4: a layout.json with sizes of -100, 0 or 100000, wrong types, deep
// nesting, a device or a FIFO never stops the window from opening. A valid size larger
// than the monitor is cut to it. A layout that is a link to a device, or a FIFO, is not
// replaced either (issue 20): the window says it could not save the layout.
TEST_F(WindowX11Files, BadLayoutFilesNeverStopTheWindowFromOpening) {
  const std::string layout = path("config/gimbal-lab/layout.json");
  struct Case {
    std::string name, text;
    bool warns;
  };
  const std::vector<Case> cases = {
      {"negative", R"({"window": {"width": -100, "height": -100}})", true},
      {"zero", R"({"window": {"width": 0, "height": 0}})", true},
      {"huge", R"({"window": {"width": 100000, "height": 100000, "x": 5, "y": 5}})", true},
      {"types", R"({"window": {"width": "wide"}, "fontScale": null})", true},
      {"deep", std::string(100000, '['), true},
      {"overflow", R"({"fontScale": 1e999})", true},
      {"larger than the monitor, off it", R"({"window": {"width": 8000, "height": 6000,
        "x": 30000, "y": -30000}, "fontScale": 3})",
       false},
      {"/dev/zero", "", true},
      {"fifo", "", true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    fs::remove_all(path("config"));
    fs::create_directories(path("config/gimbal-lab"));
    if (c.name == "/dev/zero") {
      fs::create_symlink("/dev/zero", layout);
    } else if (c.name == "fifo") {
      ASSERT_EQ(mkfifo(layout.c_str(), 0600), 0);
    } else {
      test::writeText(layout, c.text);
    }
    auto app = launch({"--preset", "gunner-25"});
    ASSERT_FALSE(windowId_.empty());
    quit(*app);
    const std::string err = app->err();
    const bool special = c.name == "/dev/zero" || c.name == "fifo";
    if (c.warns) {
      EXPECT_EQ(err.rfind("gimbal-lab: ignoring the layout file " + layout + ": ", 0), 0u) << err;
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), special ? 2 : 1) << err;
    } else {
      EXPECT_EQ(err, "");
    }
    if (special) {
      EXPECT_NE(err.find("gimbal-lab: could not save the layout: cannot write " + layout +
                         ": not a regular file\n"),
                std::string::npos)
          << err;
      EXPECT_TRUE(c.name == "fifo" ? fs::is_fifo(layout) : fs::is_symlink(layout));
      continue;
    }
    // The window saved the size it had: within the 1920x1080 screen, and a valid layout.
    const std::string saved = test::readText(layout);
    EXPECT_NE(saved.find("\"width\""), std::string::npos) << saved;
    const auto number = [&saved](const std::string& key) {
      const std::size_t at = saved.find("\"" + key + "\": ");
      return at == std::string::npos ? -1 : std::stoi(saved.substr(at + key.size() + 4));
    };
    EXPECT_LE(number("height"), 1080) << saved;
    EXPECT_LE(number("width"), 1920) << saved;
    EXPECT_GE(number("height"), 16) << saved;
    EXPECT_GE(number("width"), 16) << saved;
  }
}

// Issue 13, item 9: --state may name a file that does not exist yet; Ctrl+S creates it.
TEST_F(WindowX11Files, ANewStateFileIsCreatedByCtrlS) {
  const std::string file = path("sub/new.json");
  auto app = launch({"--state", file});
  waitForLine(*app, "state file " + file + " (new: Ctrl+S creates it)");
  EXPECT_FALSE(fs::exists(file));
  key("ctrl+s");
  waitForLine(*app, "saved the state to " + file);
  quit(*app);
  EXPECT_NO_THROW(labs::loadStateFile(file, AppState{}));
}

// Issue 13, item 9: with neither HOME nor XDG_CONFIG_HOME there is no state file; Ctrl+S
// and Ctrl+O say so and write nothing into the working directory.
TEST_F(WindowX11Files, WithoutHomeOrXdgConfigHomeCtrlSSaysWhyAndWritesNothing) {
  const bool stateInCwdBefore = fs::exists("state.json");
  auto app = launch({"--preset", "gunner-25"}, {{}, {"HOME", "XDG_CONFIG_HOME"}});
  waitForLine(*app, "no state file: XDG_CONFIG_HOME and HOME are both unset");
  key("ctrl+s");
  waitForLine(*app, "could not save the state: no state file");
  key("ctrl+o");
  waitForLine(*app, "could not load the state: no state file");
  quit(*app);
  EXPECT_EQ(fs::exists("state.json"), stateInCwdBefore);
  EXPECT_FALSE(fs::exists("layout.json"));
}

}  // namespace
}  // namespace gimbal
