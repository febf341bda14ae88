// The window's pure parts, without a display: the camera moves and mouse rays, and the
// key table against the help and the README.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/euler.hpp"
#include "core/mount.hpp"
#include "labs/gunner/gun_grab.hpp"
#include "labs/gunner/gunner_scene.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/lessons.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "render/camera.hpp"
#include "window/camera_control.hpp"
#include "window/key_bindings.hpp"
#include "window/layout.hpp"

namespace gimbal {
namespace {

TEST(FirstStartHint, NamesKeysThatWorkAndOnATouchScreenNoKeysAtAll) {
  const std::string keys = window::firstStartHint(false);
  EXPECT_NE(keys.find("L: lessons"), std::string::npos) << keys;
  EXPECT_NE(keys.find("F1: keys"), std::string::npos) << keys;
  ASSERT_NE(window::findBinding(GLFW_KEY_L, false), nullptr);
  EXPECT_EQ(window::findBinding(GLFW_KEY_L, false)->command, ui::Command::ToggleLessons);
  ASSERT_NE(window::findBinding(GLFW_KEY_F1, false), nullptr);
  EXPECT_EQ(window::findBinding(GLFW_KEY_F1, false)->command, ui::Command::ToggleHelp);
  // A phone has no keyboard: the hint points at what a finger can do.
  const std::string touch = window::firstStartHint(true);
  for (const window::KeyBinding& b : window::keyBindings()) {
    EXPECT_EQ(touch.find(std::string(b.keyName) + ":"), std::string::npos) << b.keyName;
  }
  EXPECT_NE(touch.find("finger"), std::string::npos) << touch;
}

TEST(CameraControl, OrbitAndZoomKeepTheTargetAndPanKeepsTheViewDirection) {
  const scene::Camera c = labs::gunner::autoCamera(GunnerState{}, 16.0f / 9);
  const float distance = (c.eye - c.target).norm();
  const scene::Camera o = window::orbit(c, 120.0f, -40.0f);
  EXPECT_EQ(o.target, c.target);
  EXPECT_NEAR((o.eye - o.target).norm(), distance, 1e-3f * distance);
  EXPECT_GT((o.eye - c.eye).norm(), 1.0f);
  const scene::Camera z = window::zoom(c, 1.0f);
  EXPECT_NEAR((z.eye - z.target).norm(), 0.9f * distance, 1e-3f * distance);
  const scene::Camera p = window::pan(c, 50.0f, 20.0f, 720);
  EXPECT_LT(((p.eye - p.target) - (c.eye - c.target)).norm(), 1e-4f);
  EXPECT_GT((p.target - c.target).norm(), 0.1f);
}

TEST(CameraControl, DraggingOnTheAimPointGivesTheLineOfSight) {
  // The renderer's own projection (render/camera) places the aim point on screen; the ray
  // back through that pixel must leave the sky sphere along the core's line of sight.
  GunnerState gun;
  gun.azimuthDeg = 135.0;
  gun.elevationDeg = 62.0;
  const scene::Camera camera = labs::gunner::autoCamera(gun, 16.0f / 9);
  const Eigen::Vector3d d = GunnerMount{deg2rad(135.0), deg2rad(62.0)}.lineOfSight();
  Eigen::Vector2f pixel;
  ASSERT_TRUE(render::projectToPixel(
      camera, labs::gunner::kMountPosition + labs::gunner::kSkyRadius * d.cast<float>(), 1280, 720,
      pixel));
  const Eigen::Vector3d sky = labs::gunner::skyDirection(
      camera.eye, window::pixelRay(camera, pixel.x(), pixel.y(), 1280, 720), d,
      labs::gunner::kSkyRadius);
  EXPECT_GT(sky.normalized().dot(d), std::cos(deg2rad(0.1)));
}

// The README's key table: the first column of its "| Key | Action |" rows.
std::string readmeKeyColumn() {
  std::ifstream in(README_PATH);
  std::string line, column;
  bool inTable = false;
  while (std::getline(in, line)) {
    if (line.rfind("| Key | Action |", 0) == 0) inTable = true;
    if (inTable && line.empty()) break;
    if (inTable) column += line.substr(0, line.find('|', 1)) + "\n";
  }
  return column;
}

TEST(KeyBindings, EveryCommandHasAKeyAndEveryKeyIsInTheHelpAndTheReadme) {
  for (ui::Command command : ui::kAllCommands) {
    bool bound = false;
    for (const window::KeyBinding& b : window::keyBindings()) bound |= b.command == command;
    EXPECT_TRUE(bound) << static_cast<int>(command);
  }
  const std::string readme = readmeKeyColumn();
  ASSERT_FALSE(readme.empty());
  labs::Labs labs;
  for (const auto& lab : labs.all()) {
    const std::vector<window::HelpRow> rows = window::helpRows(*lab);
    const auto inHelp = [&rows](const std::string& keyName, const std::string& action) {
      for (const window::HelpRow& row : rows) {
        if (row.action == action && row.keys.find(keyName) != std::string::npos) return true;
      }
      return false;
    };
    for (const window::KeyBinding& b : window::keyBindings()) {
      const std::string action = window::describe(b.command, *lab);
      if (action.empty()) continue;  // does nothing in this lab, so the help leaves it out
      EXPECT_TRUE(inHelp(b.keyName, action)) << lab->name() << ": " << b.keyName;
      EXPECT_NE(readme.find(b.keyName), std::string::npos) << b.keyName;
    }
    for (const labs::LabKey& k : lab->keys()) {
      EXPECT_TRUE(inHelp(k.keys, k.description)) << lab->name() << ": " << k.keys;
      EXPECT_NE(readme.find(k.keys), std::string::npos) << k.keys;
      // A lab's key must not hide a window key.
      EXPECT_EQ(window::findBinding(k.key, false), nullptr) << lab->name() << ": " << k.keys;
    }
  }
}

// A presentation clicker sends PageDown and PageUp: they step the lessons as N and B do.
TEST(KeyBindings, APresentationClickerStepsTheLessons) {
  ASSERT_NE(window::findBinding(GLFW_KEY_PAGE_DOWN, false), nullptr);
  ASSERT_NE(window::findBinding(GLFW_KEY_PAGE_UP, false), nullptr);
  EXPECT_EQ(window::findBinding(GLFW_KEY_PAGE_DOWN, false)->command,
            window::findBinding(GLFW_KEY_N, false)->command);
  EXPECT_EQ(window::findBinding(GLFW_KEY_PAGE_UP, false)->command,
            window::findBinding(GLFW_KEY_B, false)->command);
}

TEST(KeyBindings, TheDigitsSnapOnlyToTheValuesTheLabHas) {
  const labs::Labs& labs = labs::registry();
  const labs::Lab& gunner = labs.of("gunner");
  EXPECT_EQ(window::describe(ui::Command::Snap3, gunner), "snap elevation to 0°, 25°, 80°, 90°");
  EXPECT_EQ(window::describe(ui::Command::Snap4, gunner), "");  // the gunner has no −90°
  EXPECT_NE(window::describe(ui::Command::Snap4, labs.of("gimbal")).find("−90°"),
            std::string::npos);
}

// A default state seen through `camera`.
AppState seenThrough(const scene::Camera& camera) {
  AppState s;
  s.camera = camera;
  return s;
}

TEST(CameraControl, TheWheelAndPanningStayWithinTheStateLimits) {
  const scene::Camera c = labs::gunner::autoCamera(GunnerState{}, 16.0f / 9);
  // Any number of wheel steps, at once or one by one, ends at the nearest or farthest
  // distance a state may hold, never at the target or at infinity.
  for (float steps : {1e6f, -1e6f, 1e30f, -1e30f}) {
    const float d = (window::zoom(c, steps).eye - c.target).norm();
    const double limit = steps > 0 ? camera_limits::kMinDistance : camera_limits::kMaxDistance;
    EXPECT_NEAR(d, limit, 0.02 * limit);
  }
  scene::Camera z = c;
  for (int i = 0; i < 2000; ++i) z = window::zoom(z, 1.0f);
  EXPECT_NO_THROW(labs::validateState(seenThrough(z)));
  for (int i = 0; i < 2000; ++i) z = window::zoom(z, -1.0f);
  EXPECT_NO_THROW(labs::validateState(seenThrough(z)));
  // Panning a long way stops the target at the limit, with the view unchanged.
  scene::Camera p = c;
  for (int i = 0; i < 1000; ++i) p = window::pan(p, 1e5f, -1e5f, 100);
  EXPECT_LE(p.target.cwiseAbs().maxCoeff(), camera_limits::kMaxTargetCoordinate);
  EXPECT_LT(((p.eye - p.target) - (c.eye - c.target)).norm(), 1e-3f);
  EXPECT_NO_THROW(labs::validateState(seenThrough(p)));
}

// The window's state changes, as app/window/{commands,input}.cpp make them: mouse orbit,
// pan and wheel with any amounts, the camera presets, the arrow keys (clamped to each
// parameter's range), the digit snaps, every lab's own keys, the sweep at any time, the
// lesson steps, Tab and U, typed slider values. After each, what the window keeps (keepValid: the
// state, if it passes labs::validateState, else the one before) must save and load back the same.
TEST(WindowStates, EveryStateTheWindowCanProduceSavesAndLoadsBackTheSame) {
  labs::Labs labs;
  labs::Lessons lessons(labs);
  std::mt19937_64 random(2024);
  const auto uniform = [&random](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  // Mouse amounts from a pixel to absurd, either sign.
  const auto amount = [&] {
    return static_cast<float>(std::pow(10.0, uniform(-1, 7)) * (random() % 2 ? 1 : -1));
  };
  AppState state;
  int refused = 0;
  for (int i = 0; i < 30000; ++i) {
    AppState next = state;
    labs::Lab& lab = labs.of(next.lab);
    const scene::Camera camera = lab.cameraFor(next, 16.0f / 9);
    bool cameraMove = false;
    switch (random() % 12) {
      case 0:
        next.camera = window::orbit(camera, amount(), amount());
        cameraMove = true;
        break;
      case 1:
        next.camera =
            window::pan(camera, amount(), amount(), 1 + static_cast<int>(random() % 4000));
        cameraMove = true;
        break;
      case 2:
        next.camera = window::zoom(camera, amount() / 1000.0f);
        cameraMove = true;
        break;
      case 3: {
        const std::vector<labs::CameraPreset> presets = lab.cameraPresets();
        const labs::CameraView view = presets[random() % presets.size()].view;
        if (view == labs::CameraView::Auto) {
          next.camera.reset();
        } else {
          next.camera = lab.presetCamera(view, next, 16.0f / 9);
        }
        cameraMove = true;
        break;
      }
      case 4:
      case 5: {
        const labs::KeyRoles roles = lab.keyRoles();
        const labs::Parameter* p = random() % 3 == 0 ? roles.horizontal
                                   : random() % 2    ? roles.vertical
                                                     : roles.third;
        if (p) {
          double& value = p->field(next);
          value = std::clamp(value + (random() % 2 ? 10.0 : -1.0) * (random() % 2 ? 1 : -1), p->min,
                             p->max);
        }
        break;
      }
      case 6: {
        const labs::KeyRoles roles = lab.keyRoles();
        if (roles.vertical && !roles.snaps.empty()) {
          roles.vertical->field(next) = roles.snaps[random() % roles.snaps.size()];
        }
        break;
      }
      case 7: {
        std::vector<labs::LabKey> keys = lab.keys();
        if (keys.empty()) break;
        // Held keys repeat: a burst of them.
        const labs::LabKey& key = keys[random() % keys.size()];
        for (int n = 1 + static_cast<int>(random() % (key.repeats ? 50 : 1)); n > 0; --n) {
          key.apply(next);
        }
        lab.step(next, uniform(0, 0.1), {});
        break;
      }
      case 8:
        lab.setPlaying(next, true);
        lab.step(next, uniform(0, 1e3), {});
        break;
      case 9:
        lessons.go(static_cast<int>(random() % static_cast<unsigned>(lessons.stepCount())), next);
        break;
      case 10: {
        // Ctrl+click on a slider types any finite number (ui::Widgets::angle refuses the
        // rest); the sliders with a range clamp to it.
        const std::vector<labs::Parameter>& parameters = lab.parameters();
        const labs::Parameter& p = parameters[random() % parameters.size()];
        const double typed[] = {uniform(-2e6, 2e6), 1e300, -1e300, 90.5, -1e6, 1e6};
        p.field(next) = std::clamp(typed[random() % std::size(typed)], p.min, p.max);
        break;
      }
      default:
        next.lab = labs.after(next.lab);
        next.showPanels = random() % 2;
        break;
    }
    try {
      labs::validateState(next);
      state = next;
    } catch (const StateError& e) {
      // The window's own camera moves always stay within the limits; a key pushed far
      // enough may not, and is then undone.
      ASSERT_FALSE(cameraMove) << e.what();
      ++refused;
    }
    const std::string text = labs::stateToJson(state);
    const AppState loaded = labs::stateFromJson(text, AppState{});
    ASSERT_EQ(labs::stateToJson(loaded), text) << "step " << i;
    ASSERT_EQ(loaded.camera.has_value(), state.camera.has_value());
    if (state.camera) {
      ASSERT_EQ(loaded.camera->eye, state.camera->eye);
      ASSERT_EQ(loaded.camera->target, state.camera->target);
      ASSERT_EQ(loaded.camera->up, state.camera->up);
      ASSERT_EQ(loaded.camera->fovYDegrees, state.camera->fovYDegrees);
    }
  }
  EXPECT_GT(refused, 100);  // the typed values past the limits
}

std::string layoutError(const std::string& text) {
  try {
    window::parseLayout(text);
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

TEST(Layout, ReadsBackWhatItWritesAndRefusesEveryValueOutOfRange) {
  window::Layout layout;
  layout.x = -40;
  layout.y = 30000;
  layout.width = 16;
  layout.height = 8192;
  layout.fontScale = 0.5f * 1.25f * 1.25f * 1.25f;
  layout.highContrast = true;
  layout.lessonsOpen = true;
  layout.sidebarRight = true;
  EXPECT_EQ(window::layoutToJson(window::parseLayout(window::layoutToJson(layout))),
            window::layoutToJson(layout));
  EXPECT_TRUE(window::parseLayout(R"({"sidebar": "right"})").sidebarRight);
  EXPECT_EQ(layoutError("{}"), "");
  for (const auto& [text, part] : std::vector<std::pair<std::string, std::string>>{
           {R"({"window": {"width": -100, "height": -100}})",
            "window.width must be an integer within [16, 8192], got -100"},
           {R"({"window": {"width": 0, "height": 0}})", "got 0"},
           {R"({"window": {"width": 100000, "height": 100000}})", "got 100000"},
           {R"({"window": {"width": 18446744073709551615}})", "got 18446744073709551615"},
           {R"({"window": {"width": 1e999}})", "number overflow"},
           {R"({"window": {"height": 900.5}})", "window.height must be an integer"},
           {R"({"window": {"height": "900"}})", "got '900'"},
           {R"({"window": {"x": 10}})", "window.x and window.y go together"},
           {R"({"window": {"x": 10, "y": -99999}})", "window.y"},
           {R"({"window": [1]})", "must be a JSON object"},
           {R"({"fontScale": 0})", "fontScale must be within [0.5, 3], got 0"},
           {R"({"sidebar": "middle"})", "sidebar must be \"left\" or \"right\", got 'middle'"},
           {R"({"fontScale": 1e300})", "fontScale"},
           {R"({"fontScale": null})", "must be a number"},
           {R"({"highContrast": 1})", "true or false"},
           {R"({"lessons": "yes"})", "true or false"},
           {R"({"windows": {}})", "unknown key 'windows'"},
           {"[" + std::string(100000, '['), "nested deeper"},
           {"", "parse error"}}) {
    EXPECT_NE(layoutError(text).find(part), std::string::npos)
        << text.substr(0, 80) << ": " << layoutError(text);
  }
}

}  // namespace
}  // namespace gimbal
