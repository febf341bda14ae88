// Legible at every classroom size: every preset, and every lesson step asked and answered,
// at the projector and screen sizes classrooms have, with no sidebar row wider than the
// sidebar (a row that is gets cut, and scrolls it sideways).
// The panels run through the frame composer as snapshot runs them, with fonts of the scale;
// the scene is not drawn, as it does not change the rows.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "frame/frame_composer.hpp"
#include "labs/lessons.hpp"
#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "render/headless_renderer.hpp"
#include "state/presets.hpp"
#include "ui/theme.hpp"

namespace gimbal::labs {
namespace {

struct Size {
  int width, height;
};
// 1024×768 and 1280×720 projectors, a 1366×768 laptop, a 1920×1080 screen, a tablet held
// upright (768×1024 CSS pixels at 1×) and a phone (390×844); upright, the panels are a
// sheet below the scene.
const std::vector<Size> kSizes = {{1024, 768},  {1280, 720}, {1366, 768},
                                  {1920, 1080}, {768, 1024}, {390, 844}};
// The font scales: the window's default, and the projector's larger ones (--scale).
const std::vector<float> kScales = {1.0f, 1.5f, 2.0f};

// How far the sidebar's widest row of `state` reaches past its edge, with the lessons'
// section drawn by `lessons` when not null.
float overflowOf(render::HeadlessRenderer& renderer, float scale, const AppState& state, Size size,
                 Labs& labs, Lessons* lessons) {
  frame::FrameSpec spec;
  spec.width = size.width;
  spec.height = size.height;
  spec.uiUnit = scale;
  spec.settle = true;
  float overflow = 0.0f;
  frame::FrameHooks hooks;
  hooks.panels = [&](const FrameLayout& layout, AppState& shown, const LabView& view) {
    ui::applyTheme(false, scale);
    PanelOptions options;
    bool open = true;
    if (lessons) {
      options.lessonsOpen = &open;
      options.lessons = [&](bool& isOpen) { return lessons->draw(shown, {}, isOpen); };
    }
    overflow =
        drawSidebar(layout, shown, labs, view, render::Overlay::bigFont(), options).overflowPx;
    return false;
  };
  AppState shown = state;
  std::string error;
  const render::Image image = renderer.renderFrame(
      size.width, size.height,
      [&](render::Renderer& r, render::Overlay& o, render::Framebuffer& target) {
        hooks.target = [&] { return frame::FrameHooks::Target{&target, false}; };
        frame::composeFrame(shown, labs, spec, hooks, r, o, target);
      },
      error);
  EXPECT_EQ(error, "");
  return overflow;
}

std::unique_ptr<render::HeadlessRenderer> rendererAt(float scale) {
  render::OverlayOptions fonts;
  fonts.fontPixels *= scale;
  fonts.bigFontPixels *= scale;
  std::string error;
  auto renderer = render::HeadlessRenderer::create(backends::Backend::Auto, error, fonts);
  EXPECT_NE(renderer, nullptr) << error;
  return renderer;
}

std::string where(const std::string& what, Size size, float scale, float overflow) {
  char text[160];
  std::snprintf(text, sizeof text, "%s at %dx%d, scale %.1f: a row %.0f px past the sidebar",
                what.c_str(), size.width, size.height, scale, overflow);
  return text;
}

// The sizes are the outer loops: a frame of another size than the last reallocates the
// multisampled framebuffer, which costs more than the frame.
TEST(Layout, NoPresetsRowIsWiderThanTheSidebar) {
  for (const float scale : kScales) {
    const auto renderer = rendererAt(scale);
    ASSERT_NE(renderer, nullptr);
    for (const Size size : kSizes) {
      for (const std::string& preset : presetNames()) {
        const AppState state = stateFromJson(presetJson(preset), AppState{});
        Labs labs;
        const float overflow = overflowOf(*renderer, scale, state, size, labs, nullptr);
        EXPECT_EQ(overflow, 0.0f) << where(preset, size, scale, overflow);
      }
    }
  }
}

TEST(Layout, NoLessonStepsRowIsWiderThanTheSidebarAskedOrAnswered) {
  for (const float scale : kScales) {
    const auto renderer = rendererAt(scale);
    ASSERT_NE(renderer, nullptr);
    for (const Size size : kSizes) {
      Labs labs;
      Lessons lessons(labs);
      for (int step = 0; step < lessons.stepCount(); ++step) {
        AppState state;
        lessons.go(step, state);
        const std::string title = lessons.current().title;
        const float asked = overflowOf(*renderer, scale, state, size, labs, &lessons);
        EXPECT_EQ(asked, 0.0f) << where(title + " (asked)", size, scale, asked);
        lessons.reveal();
        const float answered = overflowOf(*renderer, scale, state, size, labs, &lessons);
        EXPECT_EQ(answered, 0.0f) << where(title + " (answered)", size, scale, answered);
      }
    }
  }
}

}  // namespace
}  // namespace gimbal::labs
