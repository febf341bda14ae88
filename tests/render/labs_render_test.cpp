// Every registered lab rendered headlessly (OSMesa or EGL, llvmpipe) through the path
// `snapshot` uses: its view's scene and the panels drawn from that same view.
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "render/headless_renderer.hpp"

namespace gimbal::labs {
namespace {

render::Image renderLab(render::HeadlessRenderer& renderer, const AppState& state) {
  const Lab& lab = registry().of(state.lab);
  const std::unique_ptr<LabView> view = lab.view(state);
  const FrameLayout layout = frameLayout(320, 180, 1.0f, true, false);
  const std::function<void()> panels = [&] {
    drawPanels(layout, state, *view, render::Overlay::bigFont());
  };
  std::string error;
  render::Image image = renderer.render(view->scene(lab.cameraFor(state, layout.scene.aspect())),
                                        320, 180, layout.scene, &panels, error);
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

TEST(EveryLab, RendersItsSceneAndPanelsHeadless) {
  std::string error;
  const auto renderer = render::HeadlessRenderer::create(backends::Backend::Auto, error);
  ASSERT_NE(renderer, nullptr) << error;
  std::vector<render::Image> images;
  for (const auto& lab : registry().all()) {
    AppState s;
    s.lab = lab->name();
    images.push_back(renderLab(*renderer, s));
    ASSERT_EQ(images.back().width, 320) << lab->name();
    // A picture, not a cleared framebuffer: sky, models, lines and text.
    EXPECT_GT(distinctColours(images.back()), 200u) << lab->name();
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    for (std::size_t j = i + 1; j < images.size(); ++j) {
      EXPECT_NE(images[i].rgba, images[j].rgba) << i << " " << j;
    }
  }
}

}  // namespace
}  // namespace gimbal::labs
