// The window run as a real process on an X server (each ctest entry wraps its binary in
// xvfb-run), driven by real X input events from xdotool: the fixture that starts it, sends it
// keys and clicks, waits for what it prints and takes its screenshots, and snapshot's image
// of a state to compare them with.
#pragma once

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app_process.hpp"
#include "image_compare.hpp"
#include "run_command.hpp"
#include "screen_grab.hpp"

namespace gimbal::test {

inline const char* const kXdotool = "/usr/bin/xdotool";

inline void sleepSeconds(double s) {
  std::this_thread::sleep_for(std::chrono::duration<double>(s));
}

// The window and snapshot draw with the same llvmpipe and the same code; on this machine
// they agree to the byte. The bounds leave room only for a rounding difference between
// the GLX and OSMesa paths, far below what a moved gun or another readout changes.
inline constexpr int kMaxChannel = 4;
inline constexpr double kMeanChannel = 0.01;

class WindowX11 : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("gimbal-window-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    // Off every window, so no control is hovered when a screenshot is taken.
    test::run(kXdotool, {"mousemove", "1919", "1079"});
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(dir_);
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::unique_ptr<test::AppProcess> launch(std::vector<std::string> args,
                                           test::Environment env = {}) {
    args.insert(args.begin(), "window");
    if (std::find(env.unset.begin(), env.unset.end(), "XDG_CONFIG_HOME") == env.unset.end()) {
      env.set["XDG_CONFIG_HOME"] = path("config");
    }
    env.set["GIMBAL_LAB_WIDGET_RECTS"] = path("rects.txt");
    std::filesystem::remove(path("rects.txt"));
    auto app = std::make_unique<test::AppProcess>(GIMBAL_LAB_EXE, args, env, path("app"));
    // The rectangles file appears after the first frame with panels.
    for (int i = 0; i < 500 && !std::filesystem::exists(path("rects.txt")); ++i) sleepSeconds(0.02);
    EXPECT_TRUE(std::filesystem::exists(path("rects.txt"))) << app->err();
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
  std::string waitForLine(const test::AppProcess& app, const std::string& text,
                          double seconds = 5) {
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
  std::string screenshot(const test::AppProcess& app) {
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

  // Ctrl+Q. The window may close between the key's press and its release: xdotool then
  // fails on the window that is gone, after it pressed Ctrl (on the focused window it sends
  // through XTEST, into the server's own key state). The keys are released without a
  // window, so that none stays held on this -noreset server for the next test.
  void quit(test::AppProcess& app) {
    std::string output;
    test::run(kXdotool, {"key", "--window", windowId_, "ctrl+q"}, &output);
    test::run(kXdotool, {"keyup", "ctrl", "q"}, &output);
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

  std::filesystem::path dir_;
  std::string windowId_;
};

inline std::string gunnerState(double elevation) {
  return R"({"scene": "gunner", "gunner": {"azimuth": 135, "elevation": )" +
         std::to_string(elevation) + "}}\n";
}

// Pixels of the DOF readout's colours (panels.cpp: green for 2, red for 1) inside the
// readout panel's corner.
inline int countColor(const test::RgbaImage& image, int r, int g, int b) {
  int n = 0;
  for (int y = 12; y < 300; ++y) {
    for (int x = 12; x < 420; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (std::abs(p[0] - r) <= 2 && std::abs(p[1] - g) <= 2 && std::abs(p[2] - b) <= 2) ++n;
    }
  }
  return n;
}

}  // namespace gimbal::test
