// Every registered lab rendered headlessly (OSMesa or EGL, llvmpipe) through the frame
// composer `snapshot` and the window use, and a lab added from the test directory
// (tests/labs/throwaway/) the same way.
#include <gtest/gtest.h>
#include <imgui_internal.h>  // ImTextCharFromUtf8

#include <set>

#include "frame/frame_composer.hpp"
#include "labs/lessons.hpp"
#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "render/headless_renderer.hpp"
#include "throwaway/throwaway_lab.hpp"

namespace gimbal::labs {
namespace {

constexpr int kWidth = 320, kHeight = 180;

render::Image renderLab(render::HeadlessRenderer& renderer, const AppState& state,
                        const Labs& labs = registry()) {
  frame::FrameSpec spec;
  spec.width = kWidth;
  spec.height = kHeight;
  spec.uiUnit = 1.0f;
  spec.settle = true;
  frame::FrameHooks hooks;
  hooks.panels = [&](const FrameLayout& layout, AppState& shown, const LabView& view) {
    drawPanels(layout, shown, view, render::Overlay::bigFont(), labs);
    return false;
  };
  AppState shown = state;
  std::string error;
  render::Image image = renderer.renderFrame(
      kWidth, kHeight,
      [&](render::Renderer& r, render::Overlay& o, render::Framebuffer& target) {
        frame::composeFrame(shown, labs, spec, hooks, r, o, target);
      },
      error);
  EXPECT_EQ(error, "");
  return image;
}

std::size_t distinctColours(const render::Image& image) {
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    colours.insert(image.rgba[i] | image.rgba[i + 1] << 8 | image.rgba[i + 2] << 16);
  }
  return colours.size();
}

class EveryLab : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    renderer = render::HeadlessRenderer::create(backends::Backend::Auto, error).release();
    ASSERT_NE(renderer, nullptr) << error;
  }
  static void TearDownTestSuite() { delete renderer; }
  static render::HeadlessRenderer* renderer;
};
render::HeadlessRenderer* EveryLab::renderer = nullptr;

TEST_F(EveryLab, RendersItsSceneAndPanelsHeadless) {
  std::vector<render::Image> images;
  for (const auto& lab : registry().all()) {
    AppState s;
    s.lab = lab->name();
    images.push_back(renderLab(*renderer, s));
    ASSERT_EQ(images.back().width, kWidth) << lab->name();
    // A picture, not a cleared framebuffer: sky, models, lines and text.
    EXPECT_GT(distinctColours(images.back()), 200u) << lab->name();
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    for (std::size_t j = i + 1; j < images.size(); ++j) {
      EXPECT_NE(images[i].rgba, images[j].rgba) << i << " " << j;
    }
  }
}

// The scene's part of the image (right of the sidebar) differs in this many pixels.
int sceneDifference(const render::Image& a, const render::Image& b) {
  const FrameLayout layout = frameLayout(kWidth, kHeight, 1.0f, true, false);
  int differing = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = layout.scene.x; x < layout.scene.x + layout.scene.width; ++x) {
      const std::size_t i = 4 * (static_cast<std::size_t>(y) * kWidth + x);
      differing += a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] ||
                   a.rgba[i + 2] != b.rgba[i + 2];
    }
  }
  return differing;
}

TEST_F(EveryLab, ANewLabFromTheTestDirectoryRendersAndItsAngleMovesThePicture) {
  const auto labs = throwaway::labsWithThrowaway();
  AppState s;
  s.lab = "throwaway";
  const render::Image at10 = renderLab(*renderer, s, *labs);
  s.section<throwaway::ThrowawayState>().angleDeg = 60.0;
  const render::Image at60 = renderLab(*renderer, s, *labs);
  const render::Image again = renderLab(*renderer, s, *labs);
  ASSERT_EQ(at10.width, kWidth);
  EXPECT_GT(distinctColours(at10), 50u);  // the sky, the bar, the panels' text
  EXPECT_GT(sceneDifference(at10, at60), 200) << "the bar did not turn";
  EXPECT_EQ(at60.rgba, again.rgba);
}

// Issue 21: a teacher's lesson file in German, French, Polish and Greek, drawn in the
// lessons panel with the window's own font: every letter has its glyph (none falls back to
// ImGui's "?"), and the answer reads as written.
TEST_F(EveryLab, ALessonFileInOtherLanguagesDrawsEveryLetterFromTheFont) {
  Labs labs;
  Lessons lessons(labs, {loadLessonFile(OTHER_LANGUAGES_LESSONS, labs)});
  AppState state;
  lessons.go(0, state);
  lessons.reveal();
  std::string text;
  std::vector<unsigned> missing;
  frame::FrameSpec spec;
  spec.width = 1280;
  spec.height = 720;
  spec.uiUnit = 1.0f;
  frame::FrameHooks hooks;
  hooks.panels = [&](const FrameLayout&, AppState& shown, const LabView&) {
    ui::Transcript transcript;
    ImGui::Begin("lessons");
    bool open = true;
    lessons.draw(shown, {}, open);
    ImGui::End();
    text = transcript.text();
    for (const char* c = text.c_str(); *c;) {
      unsigned codepoint = 0;
      c += ImTextCharFromUtf8(&codepoint, c, nullptr);
      if (codepoint >= ' ' &&
          !ImGui::GetFont()->FindGlyphNoFallback(static_cast<ImWchar>(codepoint))) {
        missing.push_back(codepoint);
      }
    }
    return false;
  };
  std::string error;
  renderer->renderFrame(
      spec.width, spec.height,
      [&](render::Renderer& r, render::Overlay& o, render::Framebuffer& target) {
        frame::composeFrame(state, labs, spec, hooks, r, o, target);
      },
      error);
  ASSERT_EQ(error, "");
  EXPECT_NE(text.find("Πόσοι βαθμοί ελευθερίας μένουν;"), std::string::npos) << text;
  EXPECT_NE(text.find("Effektive Freiheitsgrade: 1 bei e = 90.0°"), std::string::npos) << text;
  EXPECT_NE(text.find("Zażółć gęślą jaźń"), std::string::npos) << text;
  EXPECT_EQ(missing, std::vector<unsigned>()) << text;
}

}  // namespace
}  // namespace gimbal::labs
