// The interactive window run as a real process on an X server (the ctest entry wraps this
// binary in xvfb-run), driven by real X input events from xdotool. Its screenshots are
// compared with `gimbal-lab snapshot` of the same state and size, which is what the window
// promises to show.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app_process.hpp"
#include "image_compare.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/state_file.hpp"
#include "run_command.hpp"
#include "screen_grab.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using test::AppProcess;

const char* const kXdotool = "/usr/bin/xdotool";

void sleepSeconds(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// The window and snapshot draw with the same llvmpipe and the same code; on this machine
// they agree to the byte. The bounds leave room only for a rounding difference between
// the GLX and OSMesa paths, far below what a moved gun or another readout changes.
constexpr int kMaxChannel = 4;
constexpr double kMeanChannel = 0.01;

class WindowX11 : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("gimbal-window-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // Off every window, so no control is hovered when a screenshot is taken.
    test::run(kXdotool, {"mousemove", "1919", "1079"});
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::unique_ptr<AppProcess> launch(std::vector<std::string> args, test::Environment env = {}) {
    args.insert(args.begin(), "window");
    if (std::find(env.unset.begin(), env.unset.end(), "XDG_CONFIG_HOME") == env.unset.end()) {
      env.set["XDG_CONFIG_HOME"] = path("config");
    }
    env.set["GIMBAL_LAB_WIDGET_RECTS"] = path("rects.txt");
    fs::remove(path("rects.txt"));
    auto app = std::make_unique<AppProcess>(GIMBAL_LAB_EXE, args, env, path("app"));
    // The rectangles file appears after the first frame with panels.
    for (int i = 0; i < 500 && !fs::exists(path("rects.txt")); ++i) sleepSeconds(0.02);
    EXPECT_TRUE(fs::exists(path("rects.txt"))) << app->err();
    std::string ids;
    test::run(kXdotool, {"search", "--pid", std::to_string(app->pid()), "--name", "^Gimbal Lab"},
              &ids);
    std::istringstream(ids) >> windowId_;
    EXPECT_FALSE(windowId_.empty()) << "no window found: " << ids;
    sleepSeconds(0.3);
    return app;
  }

  // Sends xdotool commands to the window (after "--window ID" where a command takes it).
  void xdo(std::vector<std::string> args) {
    std::string output;
    ASSERT_EQ(test::run(kXdotool, args, &output), 0) << output;
    sleepSeconds(0.3);  // the app draws its frames for the event
  }
  void key(const std::string& keys) { xdo({"key", "--window", windowId_, keys}); }

  // Waits until the app's stdout has a line containing `text`; returns that line.
  std::string waitForLine(const AppProcess& app, const std::string& text, double seconds = 5) {
    for (double t = 0; t < seconds; t += 0.05) {
      std::istringstream out(app.out());
      for (std::string line; std::getline(out, line);) {
        if (line.find(text) != std::string::npos) return line;
      }
      sleepSeconds(0.05);
    }
    ADD_FAILURE() << "the app never printed \"" << text << "\"; stdout:\n" << app.out();
    return {};
  }

  // F12, and the path the app says it saved the screenshot to.
  std::string screenshot(const AppProcess& app) {
    const std::size_t before = app.out().size();
    key("F12");
    for (double t = 0; t < 5; t += 0.05) {
      const std::string out = app.out().substr(before);
      const std::string marker = "saved the screenshot to ";
      const std::size_t at = out.find(marker);
      if (at != std::string::npos && out.find('\n', at) != std::string::npos) {
        return out.substr(at + marker.size(), out.find('\n', at) - at - marker.size());
      }
      sleepSeconds(0.05);
    }
    ADD_FAILURE() << "no screenshot message; stdout:\n" << app.out();
    return {};
  }

  void quit(AppProcess& app) {
    key("ctrl+q");
    const std::optional<int> status = app.waitFor(10);
    ASSERT_TRUE(status.has_value()) << "the window did not close on Ctrl+Q";
    EXPECT_EQ(*status, 0) << app.err();
  }

  // `snapshot` of a state file or preset at 1280×720.
  std::string snapshot(const std::vector<std::string>& source, const std::string& name) {
    std::vector<std::string> args{"snapshot", "--width", "1280",    "--height",
                                  "720",      "-o",      path(name)};
    args.insert(args.end(), source.begin(), source.end());
    std::string output;
    EXPECT_EQ(test::run(GIMBAL_LAB_EXE, args, &output), 0) << output;
    return path(name);
  }

  void expectSamePixels(const std::string& actual, const std::string& expected) {
    const test::RgbaImage a = test::loadPng(actual), b = test::loadPng(expected);
    const test::ImageDifference d = test::compareImages(a, b);
    ASSERT_TRUE(d.sameSize) << a.width << "x" << a.height << " vs " << b.width << "x" << b.height;
    EXPECT_LE(d.maxChannel, kMaxChannel) << actual << " vs " << expected;
    EXPECT_LE(d.meanChannel, kMeanChannel)
        << actual << " vs " << expected << ", " << d.pixelsDiffering << " pixels differ";
  }

  // The centre-left of a remembered control's rectangle: "x y w h" in window pixels.
  struct Rect {
    double x = 0, y = 0, w = 0, h = 0;
  };
  Rect rect(const std::string& name) {
    std::istringstream in(test::readText(path("rects.txt")));
    for (std::string n; in >> n;) {
      Rect r;
      in >> r.x >> r.y >> r.w >> r.h;
      if (n == name) return r;
    }
    ADD_FAILURE() << "no control " << name << " in rects.txt";
    return {};
  }

  fs::path dir_;
  std::string windowId_;
};

std::string gunnerState(double elevation) {
  return R"({"scene": "gunner", "gunner": {"azimuth": 135, "elevation": )" +
         std::to_string(elevation) + "}}\n";
}

// Pixels of the DOF readout's colours (panels.cpp: green for 2, red for 1) inside the
// readout panel's corner.
int countColor(const test::RgbaImage& image, int r, int g, int b) {
  int n = 0;
  for (int y = 12; y < 300; ++y) {
    for (int x = 12; x < 420; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - r) <= 2 && std::abs(p[1] - g) <= 2 && std::abs(p[2] - b) <= 2) ++n;
    }
  }
  return n;
}

TEST_F(WindowX11, FramesThenScreenshotEqualsSnapshot) {
  for (const char* preset : {"gunner-80", "gimbal-zyx-lock", "control-unwinding"}) {
    const std::string shot = path(std::string(preset) + "-window.png");
    AppProcess app(GIMBAL_LAB_EXE,
                   {"window", "--preset", preset, "--width", "1280", "--height", "720", "--frames",
                    "5", "--screenshot", shot},
                   {{{"XDG_CONFIG_HOME", path("config")}}, {}}, path("frames"));
    const std::optional<int> status = app.waitFor(30);
    ASSERT_TRUE(status.has_value());
    ASSERT_EQ(*status, 0) << app.err();
    expectSamePixels(shot, snapshot({"--preset", preset}, std::string(preset) + "-snapshot.png"));
  }
}

TEST_F(WindowX11, DraggingTheElevationSliderMovesTheGunAndTheDofReadout) {
  const fs::path cwdBefore = fs::current_path();
  const bool layoutInCwdBefore = fs::exists("layout.json");
  test::writeText(path("state.json"), gunnerState(25));
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720",
                     "--screenshot-dir", dir_.string()});
  const std::string before = screenshot(*app);

  // Press on the slider's grab at 25°, drag past the right end (90°: the slider clamps).
  const Rect r = rect("elevation");
  const int y = static_cast<int>(r.y + r.h / 2);
  const int x0 = static_cast<int>(r.x + r.w * (25.0 + 90.0) / 180.0);
  const int x1 = static_cast<int>(r.x + r.w + 40);
  xdo({"mousemove",
       "--window",
       windowId_,
       std::to_string(x0),
       std::to_string(y),
       "sleep",
       "0.2",
       "mousedown",
       "1",
       "sleep",
       "0.2",
       "mousemove",
       "--window",
       windowId_,
       std::to_string(x0 + 30),
       std::to_string(y),
       "sleep",
       "0.2",
       "mousemove",
       "--window",
       windowId_,
       std::to_string(x1),
       std::to_string(y),
       "sleep",
       "0.2",
       "mouseup",
       "1"});
  xdo({"mousemove", "1919", "1079"});
  // While the slider moved the window drew single-sampled frames; once it stopped, a still
  // one: the screen now shows what F12 saves (F12 draws a still frame itself).
  sleepSeconds(0.5);
  const test::RgbaImage onScreen = test::grabWindow(windowId_);
  const std::string after = screenshot(*app);
  // Below the first screenshot's message, which is still on the screen (and only there).
  const auto belowMessage = [](test::RgbaImage image) {
    const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 4;
    image.rgba.erase(image.rgba.begin(), image.rgba.begin() + 120 * rowBytes);
    image.height -= 120;
    return image;
  };
  const test::ImageDifference settled =
      test::compareImages(belowMessage(onScreen), belowMessage(test::loadPng(after)));
  ASSERT_TRUE(settled.sameSize) << onScreen.width << "x" << onScreen.height;
  EXPECT_LE(settled.maxChannel, kMaxChannel) << settled.pixelsDiffering << " pixels differ";

  // Ctrl+click on the azimuth slider types an exact value.
  const Rect az = rect("azimuth");
  xdo({"mousemove", "--window", windowId_, std::to_string(static_cast<int>(az.x + az.w / 2)),
       std::to_string(static_cast<int>(az.y + az.h / 2)), "sleep", "0.2", "keydown", "ctrl",
       "sleep", "0.2", "click", "1", "sleep", "0.2", "keyup", "ctrl", "sleep", "0.2"});
  // The text is selected on activation, so typing replaces it. (XTEST events to the window
  // under the pointer, which has the keyboard focus.)
  xdo({"type", "--", "-47.5"});
  xdo({"keydown", "Return", "sleep", "0.2", "keyup", "Return"});
  key("ctrl+s");
  waitForLine(*app, "saved the state to " + path("state.json"));
  quit(*app);

  // The slider set e = 90° (it clamps at its end), the typed entry a = −47.5°, in the file
  // the app saved.
  const AppState saved = labs::loadStateFile(path("state.json"), AppState{});
  EXPECT_EQ(saved.section<GunnerState>().elevationDeg, 90.0);
  EXPECT_EQ(saved.section<GunnerState>().azimuthDeg, -47.5);

  // Before and after the drag are exactly what snapshot draws at 25° and 90°.
  test::writeText(path("at25.json"), gunnerState(25));
  test::writeText(path("at90.json"), gunnerState(90));
  expectSamePixels(before, snapshot({"--state", path("at25.json")}, "at25.png"));
  expectSamePixels(after, snapshot({"--state", path("at90.json")}, "at90.png"));

  // The scene changed (the gun swung up), and the DOF readout went from green 2 to red 1.
  const test::RgbaImage a = test::loadPng(before), b = test::loadPng(after);
  EXPECT_GT(test::compareImages(a, b).pixelsDiffering, 10000u);
  EXPECT_GT(countColor(a, 89, 230, 102), 50);  // kGood
  EXPECT_EQ(countColor(a, 255, 77, 64), 0);    // kBad
  EXPECT_EQ(countColor(b, 89, 230, 102), 0);
  EXPECT_GT(countColor(b, 255, 77, 64), 50);

  // The layout went to $XDG_CONFIG_HOME/gimbal-lab/, not the working directory.
  const std::string layout = test::readText(path("config/gimbal-lab/layout.json"));
  EXPECT_NE(layout.find("\"width\": 1280"), std::string::npos) << layout;
  EXPECT_EQ(fs::current_path(), cwdBefore);
  EXPECT_EQ(fs::exists("layout.json"), layoutInCwdBefore);
  EXPECT_FALSE(fs::exists("imgui.ini"));
}

TEST_F(WindowX11, CtrlClickEntryEndsOnAQuickEnterEveryTimeAndTheKeysWorkAfterIt) {
  // A tap of Enter whose press and release reach the app between two frames: ImGui 1.86
  // alone missed it, and the entry stayed open and took every later key.
  test::writeText(path("state.json"), gunnerState(25));
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720",
                     "--screenshot-dir", dir_.string()});
  const Rect az = rect("azimuth");
  const std::string x = std::to_string(static_cast<int>(az.x + az.w / 2));
  const std::string y = std::to_string(static_cast<int>(az.y + az.h / 2));
  for (const char* value : {"120", "-33", "120", "7.5", "120", "64"}) {
    xdo({"mousemove", "--window", windowId_, x, y, "sleep", "0.2", "keydown", "ctrl", "sleep",
         "0.1", "click", "1", "sleep", "0.1", "keyup", "ctrl", "sleep", "0.2"});
    xdo({"type", "--", value});
    xdo({"key", "Return"});  // press and release back to back
    const std::size_t before = app->out().size();
    key("ctrl+s");  // a hotkey: swallowed while the entry is still open
    for (double t = 0; t < 5 && app->out().find("saved the state", before) == std::string::npos;
         t += 0.05) {
      sleepSeconds(0.05);
    }
    ASSERT_NE(app->out().find("saved the state", before), std::string::npos)
        << "the entry of " << value << " stayed open";
    EXPECT_EQ(labs::loadStateFile(path("state.json"), AppState{}).section<GunnerState>().azimuthDeg,
              std::stod(value));
  }
  quit(*app);
}

TEST_F(WindowX11, AKeyOfAnotherSceneSaysWhoseItIs) {
  auto app = launch({"--preset", "gimbal-zyx", "--width", "1280", "--height", "720"});
  key("t");
  waitForLine(*app, "T belongs to the Gunner's mount");
  quit(*app);
}

TEST_F(WindowX11, StateSavedByTheWindowLoadsBackTheSame) {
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

TEST_F(WindowX11, BadStateFileLeavesTheCurrentStateAndTheFile) {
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

TEST_F(WindowX11, IdleWindowUsesAlmostNoCpu) {
  auto app = launch({"--preset", "gunner-25"});
  sleepSeconds(1.0);  // let the settling frames after start-up finish
  constexpr double kSeconds = 3.0;
  const double start = app->cpuSeconds();
  sleepSeconds(kSeconds);
  const double percent = 100.0 * (app->cpuSeconds() - start) / kSeconds;
  std::cout << "idle CPU over " << kSeconds << " s: " << percent << " % of one core\n";
  RecordProperty("idle_cpu_percent", std::to_string(percent));
  // Generous: an app that redraws continuously uses 50–100 % here; one that waits, ~0 %.
  EXPECT_LT(percent, 20.0);
  quit(*app);
}

// Issue 13, items 2, 3 and 8: Ctrl+O of a file that once killed the window (a stack
// overflow on 100,000 nested arrays), one too large, and one whose message would have
// broken the line: each is a one-line status, the state stays, the window lives on.
TEST_F(WindowX11, HostileStateFilesOnCtrlOKeepTheWindowAndItsState) {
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
// than the monitor is cut to it.
TEST_F(WindowX11, BadLayoutFilesNeverStopTheWindowFromOpening) {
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
    if (c.warns) {
      EXPECT_EQ(err.rfind("gimbal-lab: ignoring the layout file " + layout + ": ", 0), 0u) << err;
      EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    } else {
      EXPECT_EQ(err, "");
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

// Issue 13, item 6: the wheel zooms within the camera limits however far it turns, and
// every state the window saves loads back ("fov": null once could not).
TEST_F(WindowX11, TheWheelStaysWithinTheCameraLimitsAndSavedStatesLoadBack) {
  test::writeText(path("state.json"), gunnerState(40));
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720",
                     "--screenshot-dir", dir_.string()});
  xdo({"mousemove", "--window", windowId_, "900", "400"});
  for (const char* button : {"4", "5"}) {  // 4: zoom in; 5: out
    xdo({"click", "--repeat", "150", "--delay", "2", button});
    key("ctrl+s");
    waitForLine(*app, "saved the state to " + path("state.json"));
    const std::string saved = test::readText(path("state.json"));
    EXPECT_EQ(saved.find("null"), std::string::npos) << saved;
    const AppState s = labs::loadStateFile(path("state.json"), AppState{});  // throws if it cannot
    ASSERT_TRUE(s.camera.has_value());
    const double distance = (s.camera->eye - s.camera->target).norm();
    if (std::string(button) == "4") {
      EXPECT_LT(distance, 0.2);
    } else {
      EXPECT_GT(distance, 150.0);
    }
    EXPECT_GE(distance, camera_limits::kMinDistance);
    EXPECT_LE(distance, camera_limits::kMaxDistance);
    key("ctrl+o");
    waitForLine(*app, "loaded the state from " + path("state.json"));
    // And a snapshot renders it.
    snapshot({"--state", path("state.json")}, std::string("zoom") + button + ".png");
  }
  quit(*app);
}

// Issue 13, item 9: --state may name a file that does not exist yet; Ctrl+S creates it.
TEST_F(WindowX11, ANewStateFileIsCreatedByCtrlS) {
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
TEST_F(WindowX11, WithoutHomeOrXdgConfigHomeCtrlSSaysWhyAndWritesNothing) {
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

// Runs without an X server: the ctest entry does not wrap this one in xvfb-run, and the
// variables are removed anyway.
TEST(WindowNoDisplay, SaysSoAndExitsWithStatusTwo) {
  const std::string dir =
      fs::temp_directory_path() / ("gimbal-nodisplay-" + std::to_string(getpid()));
  fs::create_directories(dir);
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{}, std::vector<std::string>{"window", "--preset", "gunner-25"},
        // The window's options need no command word.
        std::vector<std::string>{"--preset", "gunner-80", "--scale", "2"}}) {
    AppProcess app(GIMBAL_LAB_EXE, args, {{}, {"DISPLAY", "WAYLAND_DISPLAY"}}, dir + "/app");
    const std::optional<int> status = app.waitFor(10);
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 2);
    EXPECT_EQ(app.err(),
              "no display found (DISPLAY/WAYLAND_DISPLAY unset); use 'gimbal-lab snapshot' or run "
              "under xvfb-run\n");
    EXPECT_EQ(app.out(), "");
  }
  fs::remove_all(dir);
}

TEST(WindowNoDisplay, ListsThePresetsWithOrWithoutTheCommandWord) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--list-presets"},
        std::vector<std::string>{"window", "--list-presets"}}) {
    const test::CommandResult r = test::runCommand(GIMBAL_LAB_EXE, args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const test::CommandResult snapshot =
        test::runCommand(GIMBAL_LAB_EXE, {"snapshot", "--list-presets"});
    EXPECT_EQ(r.out, snapshot.out);
    EXPECT_NE(r.out.find("gunner-80\n"), std::string::npos);
  }
}

}  // namespace
}  // namespace gimbal
