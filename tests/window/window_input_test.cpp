// The window under real X input: its frames equal snapshot's, a slider dragged moves the gun
// and the DOF readout, typed entries end on Enter, keys of another scene, the wheel's limits,
// and an idle window's CPU.
#include <Eigen/Geometry>

#include "labs/gimbal/gimbal_grab.hpp"
#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/gunner/gunner_scene.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/panels.hpp"
#include "labs/state_file.hpp"
#include "render/camera.hpp"
#include "scene/euler_gimbal.hpp"
#include "window_fixture.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using namespace test;

// The input tests, run on an X server of their own (CMakeLists.txt).
class WindowX11Input : public WindowX11 {};

TEST_F(WindowX11Input, FramesThenScreenshotEqualsSnapshot) {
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

TEST_F(WindowX11Input, DraggingTheElevationSliderMovesTheGunAndTheDofReadout) {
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

TEST_F(WindowX11Input, CtrlClickEntryEndsOnAQuickEnterEveryTimeAndTheKeysWorkAfterIt) {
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

TEST_F(WindowX11Input, AKeyOfAnotherSceneSaysWhoseItIs) {
  auto app = launch({"--preset", "gimbal-zyx", "--width", "1280", "--height", "720"});
  key("a");
  waitForLine(*app, "A belongs to the Gunner's mount");
  quit(*app);
}

TEST_F(WindowX11Input, F2ReachesThePanelsControlsByKeyboardAndEscGivesTheKeysBack) {
  test::writeText(path("state.json"), gunnerState(25));
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720"});
  const auto saved = [&] {
    const std::size_t before = app->out().size();
    key("ctrl+s");  // Ctrl keys work with the panels by keyboard too
    for (double t = 0; t < 5 && app->out().find("saved the state", before) == std::string::npos;
         t += 0.05) {
      sleepSeconds(0.05);
    }
    return labs::loadStateFile(path("state.json"), AppState{}).section<GunnerState>();
  };
  key("F2");
  waitForLine(*app, "panels by keyboard");
  // ↓ goes from control to control: the Controls header, the scene's list, the azimuth
  // slider; the arrows no longer nudge the azimuth (1° each) on the way.
  for (int i = 0; i < 3; ++i) key("Down");
  EXPECT_EQ(saved().azimuthDeg, 135.0);
  // Space takes the slider, → moves it by its keyboard step (a hundredth of its 360°),
  // Space lets it go.
  key("space");
  key("Right");
  key("space");
  const double azimuth = saved().azimuthDeg;
  EXPECT_NEAR(azimuth, 135.0 + 3.6, 1e-9);
  EXPECT_EQ(saved().elevationDeg, 25.0);
  // Esc: the arrows nudge the scene again, by a whole degree.
  key("Escape");
  waitForLine(*app, "the scene's keys again");
  key("Right");
  EXPECT_NEAR(saved().azimuthDeg, azimuth + 1.0, 1e-9);
  quit(*app);
}

TEST_F(WindowX11Input, IdleWindowUsesAlmostNoCpu) {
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

// Issue 13, item 6: the wheel zooms within the camera limits however far it turns, and
// every state the window saves loads back ("fov": null once could not).
TEST_F(WindowX11Input, TheWheelStaysWithinTheCameraLimitsAndSavedStatesLoadBack) {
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

// A drag of the outer ring by a known pointer path, 30° round its axle: α follows by 30°
// (to the pointer's pixels), the rest stay; the window's own viewport and camera (those of
// the lab and the panels' layout) say where the ring is on the screen.
TEST_F(WindowX11Input, DraggingTheOuterRingTurnsItByThePointersAngle) {
  test::writeText(path("state.json"), R"({"scene": "gimbal",
    "gimbal": {"sequence": "ZYX", "angles": [35, 25, -20]}, "panels": true})");
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720"});
  AppState state = labs::loadStateFile(path("state.json"), AppState{});
  const labs::Lab& lab = labs::registry().of("gimbal");
  const labs::FrameLayout layout = labs::frameLayout(1280, 720, 1.0f, true, false);
  const scene::Viewport& v = layout.scene;
  const scene::Camera camera = lab.cameraFor(state, v.aspect());
  const GimbalModel model = labs::gimbal_lab::modelOf(state.section<GimbalState>());
  const Eigen::Vector3d centre = scene::kGimbalCenter.cast<double>();
  const scene::RingPlacement outer = scene::ringPlacement(model, 0);
  // A point of the outer ring the pointer takes (no other ring in front of it), on the side
  // that faces the camera, and where it goes turned 30° about the axle (z).
  std::optional<Eigen::Vector3d> from;
  for (double d = 0; d < 360 && !from; d += 5) {
    const double a = deg2rad(d);
    const Eigen::Vector3d p = centre + outer.radius * (std::cos(a) * outer.orientation.col(0) +
                                                       std::sin(a) * outer.orientation.col(1));
    const labs::Ray ray{camera.eye, (p.cast<float>() - camera.eye).normalized()};
    const std::optional<labs::gimbal_lab::RingHit> hit = labs::gimbal_lab::ringUnder(model, ray);
    // That very point (nothing in front of it), off the pins, where the ring barely moves.
    const Eigen::Vector3d across = (p - centre) - (p - centre).dot(outer.axle) * outer.axle;
    if (hit && hit->ring == 0 && (hit->point - p).norm() < 2e-3 &&
        across.norm() > 0.7 * outer.radius) {
      from = p;
    }
  }
  ASSERT_TRUE(from);
  const auto pixelOf = [&](double degrees) {
    const Eigen::Vector3d p =
        centre + Eigen::AngleAxisd(deg2rad(degrees), outer.axle) * (*from - centre);
    Eigen::Vector2f pixel;
    EXPECT_TRUE(render::projectToPixel(camera, p.cast<float>(), v.width, v.height, pixel));
    return std::pair<std::string, std::string>{std::to_string(std::lround(pixel.x() + v.x)),
                                               std::to_string(std::lround(pixel.y() + v.y))};
  };
  std::vector<std::string> drag = {
      "mousemove", "--window",  windowId_, pixelOf(0).first, pixelOf(0).second, "sleep",
      "0.2",       "mousedown", "1"};
  for (const double d : {10.0, 20.0, 30.0}) {
    const auto [x, y] = pixelOf(d);
    drag.insert(drag.end(), {"sleep", "0.1", "mousemove", "--window", windowId_, x, y});
  }
  drag.insert(drag.end(), {"sleep", "0.2", "mouseup", "1"});
  xdo(drag);
  key("ctrl+s");
  waitForLine(*app, "saved the state to");
  const GimbalState after =
      labs::loadStateFile(path("state.json"), AppState{}).section<GimbalState>();
  EXPECT_NEAR(after.alphaDeg, 65.0, 1.0);  // a pixel is about 0.3° of the ring here
  EXPECT_EQ(after.betaDeg, 25.0);
  EXPECT_EQ(after.gammaDeg, -20.0);
  EXPECT_FALSE(after.turns < kAllTurns);
  // The lab's automatic camera does not move with a ring: after the drag it is still the
  // automatic camera, not one held where it stood.
  EXPECT_FALSE(labs::loadStateFile(path("state.json"), AppState{}).camera.has_value());
  quit(*app);
}

// A drag of the aim point over the zenith, 20° of sky from azimuth 135° to 315°: the ring
// swings half a turn. The camera holds still while the aim is in the hand (the automatic one
// follows the gun), and stays where it stood after.
TEST_F(WindowX11Input, DraggingTheAimPointOverTheZenithSwingsTheRingHalfATurn) {
  test::writeText(path("state.json"), R"({"scene": "gunner",
    "gunner": {"azimuth": 135, "elevation": 80, "target": {"show": false}}, "panels": true})");
  auto app = launch({"--state", path("state.json"), "--width", "1280", "--height", "720"});
  const AppState state = labs::loadStateFile(path("state.json"), AppState{});
  const labs::Lab& lab = labs::registry().of("gunner");
  const labs::FrameLayout layout = labs::frameLayout(1280, 720, 1.0f, true, false);
  const scene::Viewport& v = layout.scene;
  const scene::Camera camera = lab.cameraFor(state, v.aspect());
  const auto sight = [](double azimuthDeg) {
    return GunnerMount{deg2rad(azimuthDeg), deg2rad(80.0)}.lineOfSight();
  };
  const Eigen::Quaterniond overTheTop = Eigen::Quaterniond::FromTwoVectors(sight(135), sight(315));
  const auto pixelOf = [&](double part) {
    const Eigen::Vector3d d = Eigen::Quaterniond::Identity().slerp(part, overTheTop) * sight(135);
    Eigen::Vector2f pixel;
    EXPECT_TRUE(render::projectToPixel(
        camera, labs::gunner::kMountPosition + labs::gunner::kSkyRadius * d.cast<float>(), v.width,
        v.height, pixel));
    return std::pair<std::string, std::string>{std::to_string(std::lround(pixel.x() + v.x)),
                                               std::to_string(std::lround(pixel.y() + v.y))};
  };
  std::vector<std::string> drag = {
      "mousemove", "--window",  windowId_, pixelOf(0).first, pixelOf(0).second, "sleep",
      "0.2",       "mousedown", "1"};
  for (int k = 1; k <= 8; ++k) {
    const auto [x, y] = pixelOf(k / 8.0);
    drag.insert(drag.end(), {"sleep", "0.1", "mousemove", "--window", windowId_, x, y});
  }
  drag.insert(drag.end(), {"sleep", "0.2", "mouseup", "1"});
  xdo(drag);
  key("ctrl+s");
  waitForLine(*app, "saved the state to");
  const AppState after = labs::loadStateFile(path("state.json"), AppState{});
  const GunnerState& gun = after.section<GunnerState>();
  // Half a turn either way round: the path passes the zenith to one side or the other by a
  // pixel, about 0.1° of sky and a degree or two of azimuth here.
  EXPECT_NEAR(std::abs(gun.azimuthDeg - 135.0), 180.0, 2.0);
  EXPECT_NEAR(gun.elevationDeg, 80.0, 0.5);
  ASSERT_TRUE(after.camera.has_value());
  EXPECT_LT((after.camera->eye - camera.eye).norm(), 1e-3f);
  EXPECT_LT((after.camera->target - camera.target).norm(), 1e-3f);
  quit(*app);
}

}  // namespace
}  // namespace gimbal
