// Scene labels read in the normal theme too: every preset's labels, drawn as the window and
// snapshot draw them at the classroom sizes, at 4.5:1 or better (WCAG 2) against what lies
// behind their text: their box over the scene's own rendered pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "render/headless_renderer.hpp"
#include "scene/high_contrast.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

Eigen::Vector3f rgbAt(const render::Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return Eigen::Vector3f(p[0], p[1], p[2]) / 255.0f;
}

// Each size with the font scale it is checked at: a projector at 1 and at 2, a laptop, and a
// phone held upright.
struct Case {
  int width, height;
  float scale;
};
const Case kCases[] = {{1280, 720, 1.0f}, {1280, 720, 2.0f}, {1024, 768, 1.0f}, {390, 844, 1.0f}};

TEST(LabelContrast, EveryPresetsLabelsReadAtFourAndAHalfToOneOverTheRenderedScene) {
  for (const Case size : kCases) {
    render::OverlayOptions fonts;
    fonts.fontPixels *= size.scale;
    fonts.bigFontPixels *= size.scale;
    std::string error;
    const auto renderer = render::HeadlessRenderer::create(backends::Backend::Auto, error, fonts);
    ASSERT_NE(renderer, nullptr) << error;
    for (const std::string& preset : presetNames()) {
      const AppState state = stateFromJson(presetJson(preset), AppState{});
      const Lab& lab = registry().of(state.lab);
      const FrameLayout layout = frameLayout(size.width, size.height, size.scale, true, false);
      const scene::Viewport& v = layout.scene;
      const scene::Scene scene = lab.view(state)->scene(lab.cameraFor(state, v.aspect()));
      // The frame with its labels, and the scene alone: what lies behind them.
      std::vector<render::PlacedLabel> placed;
      const auto draw = [&](bool labels) {
        return renderer->renderFrame(
            size.width, size.height,
            [&](render::Renderer& r, render::Overlay& overlay, render::Framebuffer& target) {
              overlay.beginFrame(size.width, size.height);
              r.draw(scene, target, v);
              if (labels) placed = overlay.drawLabels(scene, v);
              target.bindSingleSampled();  // as the frame composer draws the overlay
              overlay.endFrame();
            },
            error);
      };
      const render::Image labelled = draw(true), bare = draw(false);
      ASSERT_EQ(error, "");
      const std::string where = preset + " at " + std::to_string(size.width) + "x" +
                                std::to_string(size.height) + ", scale " +
                                std::to_string(size.scale);
      EXPECT_FALSE(placed.empty()) << where;
      for (const render::PlacedLabel& p : placed) {
        const scene::Label& label = scene.labels[p.index];
        const Eigen::Vector3f ink = scene::labelInk(label.color.head<3>(), false);
        const int x0 = static_cast<int>(std::ceil(p.topLeft.x())),
                  y0 = static_cast<int>(std::ceil(p.topLeft.y()));
        const int x1 = static_cast<int>(p.topLeft.x() + p.size.x()),
                  y1 = static_cast<int>(p.topLeft.y() + p.size.y());
        double worst = 21.0;
        bool drawn = false;
        for (int y = y0; y < y1; ++y) {
          for (int x = x0; x < x1; ++x) {
            // The box over the scene's pixel, blended as the overlay blends it.
            const Eigen::Vector3f behind = scene::kLabelBoxOpacity * scene::kLabelBox +
                                           (1.0f - scene::kLabelBoxOpacity) * rgbAt(bare, x, y);
            worst = std::min(worst, scene::contrastRatio(ink, behind));
            drawn |= (rgbAt(labelled, x, y) - rgbAt(bare, x, y)).cwiseAbs().maxCoeff() > 0.1f;
          }
        }
        EXPECT_GE(worst, 4.5) << where << ": " << label.text;
        EXPECT_TRUE(drawn) << where << ": " << label.text;
        // The box is drawn, blended as above: its column just left of the text (its top
        // row is its anti-aliased edge), to within 3 levels for most of its pixels (a leader
        // line may cross it).
        if (x0 >= v.x + 2) {
          std::vector<float> off;
          for (int y = y0; y < y1; ++y) {
            const Eigen::Vector3f expected =
                scene::kLabelBoxOpacity * scene::kLabelBox +
                (1.0f - scene::kLabelBoxOpacity) * rgbAt(bare, x0 - 1, y);
            off.push_back((rgbAt(labelled, x0 - 1, y) - expected).cwiseAbs().maxCoeff());
          }
          std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
          EXPECT_LT(off[off.size() / 2], 3.0f / 255) << where << ": " << label.text;
        }
      }
    }
  }
}

}  // namespace
}  // namespace gimbal::labs
