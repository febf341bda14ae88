// Headless rendering through the public API: a hand-made cube and line batch, read back as
// pixels. Images are small (kWidth×kHeight) to keep software rendering quick. This process
// uses OSMesa; the EGL comparisons run render_peer in fresh processes.
#include <gtest/gtest.h>
#include <imgui.h>
#include <stb_image.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "backends/gl_context.hpp"
#include "render/camera.hpp"
#include "render/headless_renderer.hpp"
#include "render/image.hpp"
#include "test_scene.hpp"

namespace gimbal::render {
namespace {

using test::cubeScene;
using test::kCubeCentre;
using test::kHeight;
using test::kWidth;
using test::makeCube;
using test::translation;

int differingPixels(const Image& a, const Image& b) {
  EXPECT_EQ(a.rgba.size(), b.rgba.size());
  int count = 0;
  for (std::size_t i = 0; i + 3 < a.rgba.size() && i + 3 < b.rgba.size(); i += 4) {
    if (std::memcmp(&a.rgba[i], &b.rgba[i], 4) != 0) ++count;
  }
  return count;
}

Eigen::Vector2i pixelOf(const scene::Scene& scene, const Eigen::Vector3f& world) {
  Eigen::Vector2f pixel;
  EXPECT_TRUE(projectToPixel(scene.camera, world, kWidth, kHeight, pixel));
  return pixel.cast<int>();
}

class HeadlessRenderTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string error;
    osmesa = HeadlessRenderer::create(backends::Backend::OSMesa, error).release();
    ASSERT_NE(osmesa, nullptr) << error;
  }
  static void TearDownTestSuite() {
    delete osmesa;
    osmesa = nullptr;
  }

  static Image render(const scene::Scene& scene, const std::function<void()>* panels = nullptr,
                      int width = kWidth, int height = kHeight, scene::Viewport viewport = {}) {
    std::string error;
    Image image = osmesa->render(scene, width, height, viewport, panels, error);
    EXPECT_EQ(image.width, width) << error;
    return image;
  }

  static HeadlessRenderer* osmesa;
};
HeadlessRenderer* HeadlessRenderTest::osmesa = nullptr;

TEST_F(HeadlessRenderTest, UsesTheRequestedBackend) {
  EXPECT_STREQ(osmesa->backendName(), "OSMesa");
  EXPECT_FALSE(osmesa->glRenderer().empty());
}

TEST_F(HeadlessRenderTest, SkyAtTheTopGroundAtTheBottomCubeInTheMiddle) {
  const scene::Scene scene = cubeScene();
  const Image image = render(scene);
  ASSERT_EQ(image.height, kHeight);
  const std::uint8_t* sky = image.pixel(kWidth / 2, 0);
  EXPECT_GT(sky[2], sky[1]);  // blue over green over red
  EXPECT_GT(sky[1], sky[0]);
  const std::uint8_t* ground = image.pixel(8, kHeight - 1);
  EXPECT_GT(ground[1], ground[0]);  // green over red over blue
  EXPECT_GT(ground[0], ground[2]);
  const Eigen::Vector2i centre = pixelOf(scene, kCubeCentre);
  const std::uint8_t* cube = image.pixel(centre.x(), centre.y());
  EXPECT_GT(cube[0], 2 * cube[1]);  // the red cube
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) ASSERT_EQ(image.rgba[i], 255);
}

TEST_F(HeadlessRenderTest, MovingOrTurningTheCubeChangesPixels) {
  scene::Scene scene = cubeScene();
  const Image still = render(scene);
  scene.meshes[0].model = translation(kCubeCentre + Eigen::Vector3f(0.5f, 0, 0));
  const Image moved = render(scene);
  scene.meshes[0].model = translation(kCubeCentre);
  scene.meshes[0].model.topLeftCorner<3, 3>() =
      Eigen::AngleAxisf(0.5f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  const Image turned = render(scene);
  EXPECT_GT(differingPixels(still, moved), 500);
  EXPECT_GT(differingPixels(still, turned), 500);
}

TEST_F(HeadlessRenderTest, TwoRendersAreByteIdentical) {
  const scene::Scene scene = test::fullScene();
  const Image first = render(scene, &test::testPanels());
  EXPECT_EQ(render(scene, &test::testPanels()).rgba, first.rgba);
}

TEST_F(HeadlessRenderTest, ReusedAcrossSizesMatchesItsFirstFrame) {
  const scene::Scene scene = cubeScene();
  const Image before = render(scene);
  const Image small = render(scene, nullptr, 160, 90);
  EXPECT_EQ(small.height, 90);
  EXPECT_EQ(small.rgba.size(), 160u * 90u * 4u);
  EXPECT_EQ(render(scene).rgba, before.rgba);
}

// The peer for frames the renderer draws partly from kept samples: a renderer that has
// drawn nothing before.
Image freshImage(const scene::Scene& scene, scene::Viewport viewport = {}) {
  std::string error;
  const auto peer = HeadlessRenderer::create(backends::Backend::OSMesa, error);
  EXPECT_NE(peer, nullptr) << error;
  return peer ? peer->render(scene, kWidth, kHeight, viewport, nullptr, error) : Image{};
}

TEST_F(HeadlessRenderTest, AnUnchangedSceneIsCopiedBackAndAChangedOneDrawn) {
  // The second frame of a scene is the first's kept copy, the panels over it drawn anew.
  scene::Scene scene = test::fullScene();
  const Image first = render(scene, &test::testPanels());
  EXPECT_EQ(render(scene, &test::testPanels()).rgba, first.rgba);
  EXPECT_EQ(render(scene).rgba, freshImage(scene).rgba);  // without the panels: none left over
  // A line's colour is in the scene too: drawn, not copied, and back again.
  scene.lines[0].vertices[1].color = {0.1f, 0.2f, 1.0f, 1.0f};
  const Image recoloured = render(scene, &test::testPanels());
  EXPECT_GT(differingPixels(recoloured, first), 100);
  scene.lines[0].vertices[1].color = test::fullScene().lines[0].vertices[1].color;
  EXPECT_EQ(render(scene, &test::testPanels()).rgba, first.rgba);
  // So is the viewport.
  EXPECT_EQ(render(scene, nullptr, kWidth, kHeight, {0, 0, kWidth / 2, kHeight}).rgba,
            freshImage(scene, {0, 0, kWidth / 2, kHeight}).rgba);
}

TEST_F(HeadlessRenderTest, AKeptBackgroundGivesTheBytesOfAFreshRenderer) {
  // Two frames in a row with one camera and environment make the renderer keep the sky and
  // ground (and the whole scene); a third with another line copies them back and draws
  // the lines only.
  scene::Scene scene = test::fullScene();
  render(scene);
  render(scene);
  scene.lines[0].widthPx = 6;
  EXPECT_EQ(render(scene).rgba, freshImage(scene).rgba);
  // Same background, the cube moved: its old depth must not hide the new position.
  scene.meshes[0].model = translation(kCubeCentre + Eigen::Vector3f(0.8f, 0, -0.6f));
  const Image moved = render(scene);
  EXPECT_EQ(moved.rgba, freshImage(scene).rgba);
  // Another sky colour or camera must be shaded, not copied.
  scene.environment.skyZenith = {0.5f, 0.1f, 0.3f};
  const Image recoloured = render(scene);
  EXPECT_GT(differingPixels(recoloured, moved), 1000);
  EXPECT_EQ(recoloured.rgba, freshImage(scene).rgba);
  scene.camera.eye.x() += 0.5f;
  EXPECT_EQ(render(scene).rgba, freshImage(scene).rgba);
}

TEST_F(HeadlessRenderTest, KeptLeadingMeshesGiveTheBytesOfAFreshRenderer) {
  // A still red cube drawn first and a moving green one after it: from the second frame on,
  // the renderer keeps the background with the red cube and draws only the green one.
  scene::Scene scene = cubeScene();
  scene.meshes.push_back({makeCube({0.1f, 0.8f, 0.1f}), translation({-1.5f, 1.0f, 1.0f}), {}});
  render(scene);
  for (float x : {-1.0f, -0.5f, 0.0f}) {
    scene.meshes[1].model = translation({x, 1.0f, 1.0f});  // partly inside the red cube
    EXPECT_EQ(render(scene).rgba, freshImage(scene).rgba) << "green cube at x = " << x;
  }
  // Moving the first cube must not bring back the kept one.
  const Image before = render(scene);
  scene.meshes[0].model = translation(kCubeCentre + Eigen::Vector3f(0, -1.0f, 0));
  const Image moved = render(scene);
  EXPECT_GT(differingPixels(moved, before), 500);
  EXPECT_EQ(moved.rgba, freshImage(scene).rgba);
}

TEST_F(HeadlessRenderTest, UnsupportedSizesAreErrors) {
  std::string error;
  EXPECT_EQ(osmesa->render(cubeScene(), 0, kHeight, {}, nullptr, error).width, 0);
  EXPECT_NE(error.find("0x180"), std::string::npos) << error;
  error.clear();
  EXPECT_EQ(osmesa->render(cubeScene(), 1 << 20, kHeight, {}, nullptr, error).width, 0);
  EXPECT_FALSE(error.empty());
  EXPECT_EQ(render(cubeScene()).width, kWidth);  // and it still renders afterwards
}

TEST_F(HeadlessRenderTest, AReplacedMeshIsDrawnWithItsOwnData) {
  // The renderer caches GPU buffers by Mesh address; a new mesh, even at a freed one's
  // address, must be uploaded again.
  scene::Scene scene = cubeScene();
  const Eigen::Vector2i centre = pixelOf(scene, kCubeCentre);
  const std::uint8_t red = render(scene).pixel(centre.x(), centre.y())[0];
  scene.meshes[0].mesh = makeCube({0.1f, 0.8f, 0.1f});
  const Image green = render(scene);
  EXPECT_GT(green.pixel(centre.x(), centre.y())[1], red / 2);
  EXPECT_LT(green.pixel(centre.x(), centre.y())[0], red / 4);
}

TEST_F(HeadlessRenderTest, MixingOsMesaAndEglInOneProcessIsRefused) {
  std::string error;
  EXPECT_EQ(HeadlessRenderer::create(backends::Backend::EGL, error), nullptr);
  EXPECT_NE(error.find("already uses OSMesa"), std::string::npos) << error;
}

TEST_F(HeadlessRenderTest, MultisamplingBlendsEdgePixels) {
  // An unlit pure red cube on the sky alone: any pixel that is neither red (blue 0) nor sky
  // (blue >= 199 for the default colours) is an edge pixel whose samples were averaged.
  scene::Scene scene = cubeScene();
  scene.environment.drawGround = false;
  scene.meshes[0].mesh = makeCube({1, 0, 0});
  scene.meshes[0].material = {0, 1, 1};
  const Image image = render(scene);
  int blended = 0, red = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    if (image.rgba[i + 2] == 0) ++red;
    if (image.rgba[i + 2] > 30 && image.rgba[i + 2] < 170) ++blended;
  }
  EXPECT_GT(red, 1000);
  EXPECT_GT(blended, 50);
}

TEST_F(HeadlessRenderTest, UndepthTestedLinesDrawOverTheMeshes) {
  // A green line through the cube's centre is hidden by the cube unless drawn on top.
  scene::Scene scene = cubeScene();
  const Eigen::Vector4f green(0, 1, 0, 1);
  const Eigen::Vector3f along(3, 0, 0);
  scene.lines.push_back(
      {{{kCubeCentre - along, green}, {kCubeCentre + along, green}}, 6, true, "through"});
  const Eigen::Vector2i centre = pixelOf(scene, kCubeCentre);
  const Image hidden = render(scene);
  const std::uint8_t* cube = hidden.pixel(centre.x(), centre.y());
  EXPECT_GT(cube[0], 2 * cube[1]);  // the red cube
  scene.lines[0].depthTested = false;
  const Image onTop = render(scene);
  EXPECT_EQ(onTop.pixel(centre.x(), centre.y())[0], 0);
  EXPECT_EQ(onTop.pixel(centre.x(), centre.y())[1], 255);
}

TEST_F(HeadlessRenderTest, ATranslucentMeshShowsWhatIsBehindItWhereverItIsListed) {
  // An unlit blue cube of opacity ½ around the red one, listed first: it is still drawn
  // after the red cube, which shows through it.
  scene::Scene scene = cubeScene();
  const Eigen::Vector2i centre = pixelOf(scene, kCubeCentre);
  const Image alone = render(scene);
  const std::uint8_t* red = alone.pixel(centre.x(), centre.y());
  scene::Material ghost;
  ghost.emissive = 1.0f;
  ghost.opacity = 0.5f;
  Eigen::Matrix4f around = translation(kCubeCentre);
  around.topLeftCorner<3, 3>() *= 1.5f;
  scene.meshes.insert(scene.meshes.begin(), {makeCube({0, 0, 1}), around, ghost});
  const Image first = render(scene);
  const std::uint8_t* seen = first.pixel(centre.x(), centre.y());
  // Half the red cube behind, half the blue in front.
  EXPECT_NEAR(seen[0], red[0] / 2.0, 2);
  EXPECT_NEAR(seen[1], red[1] / 2.0, 2);
  EXPECT_NEAR(seen[2], (red[2] + 255) / 2.0, 2);
  std::rotate(scene.meshes.begin(), scene.meshes.begin() + 1, scene.meshes.end());
  EXPECT_EQ(render(scene).rgba, first.rgba);
  // Opaque, the same cube hides the red one.
  scene.meshes.back().material.opacity = 1.0f;
  EXPECT_EQ(render(scene).pixel(centre.x(), centre.y())[0], 0);
}

TEST_F(HeadlessRenderTest, LinesFromBehindTheCameraKeepTheirWidth) {
  // A segment from the cube to a point just behind the camera and below it: on screen it
  // runs from the cube's centre down out of the image, at its full width all the way.
  scene::Scene scene = cubeScene();
  const Eigen::Vector3f forward = (scene.camera.target - scene.camera.eye).normalized();
  const Eigen::Vector3f behind = scene.camera.eye - 0.5f * forward - Eigen::Vector3f(0, 0, 1);
  const Eigen::Vector4f green(0, 1, 0, 1);
  scene.lines.push_back({{{kCubeCentre, green}, {behind, green}}, 4, false, "from-behind"});
  const Image image = render(scene);
  const Eigen::Vector2i centre = pixelOf(scene, kCubeCentre);
  int narrowest = kWidth, above = 0;
  for (int y = 0; y < kHeight; ++y) {
    int width = 0;
    for (int x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] == 0 && p[1] == 255 && p[2] == 0) ++width;
    }
    if (y < centre.y() - 3) above += width;
    if (y > centre.y() + 3) narrowest = std::min(narrowest, width);
  }
  EXPECT_EQ(above, 0);
  EXPECT_GE(narrowest, 3);  // 4 px wide, less the blended edge pixels
}

TEST_F(HeadlessRenderTest, OverlayDrawsPanelsAndLabels) {
  scene::Scene scene = cubeScene();
  const Image bare = render(scene);
  EXPECT_GT(differingPixels(bare, render(scene, &test::testPanels())), 1000);

  scene.labels.push_back({kCubeCentre, "azimuth axis", {1, 1, 1, 1}});
  EXPECT_GT(differingPixels(bare, render(scene)), 100);
  // A label behind the camera has no place on screen and must not appear.
  scene.labels[0].position = 2 * scene.camera.eye - scene.camera.target;
  EXPECT_EQ(render(scene).rgba, bare.rgba);
}

TEST_F(HeadlessRenderTest, BothFontsHaveTheGlyphsThePanelsUse) {
  // α β γ ε η φ ω θ Δ ° ± − × · ² ³ ½ ᵀ √ ≈ ≤ ≥ ⊗ ← → ↑, and basic Latin.
  const ImWchar needed[] = {0x03B1, 0x03B2, 0x03B3, 0x03B5, 0x03B7, 0x03C6, 0x03C9, 0x03B8,
                            0x0394, 0x00B0, 0x00B1, 0x2212, 0x00D7, 0x00B7, 0x00B2, 0x00B3,
                            0x00BD, 0x1D40, 0x221A, 0x2248, 0x2264, 0x2265, 0x2297, 0x2190,
                            0x2192, 0x2191, 'A',    'z',    '0',    '9'};
  std::vector<ImWchar> missing;
  const std::function<void()> panels = [&] {
    for (ImFont* font : {ImGui::GetFont(), Overlay::bigFont()}) {
      ASSERT_NE(font, nullptr);
      for (ImWchar c : needed) {
        if (!font->FindGlyphNoFallback(c)) missing.push_back(c);
      }
    }
  };
  render(cubeScene(), &panels);
  EXPECT_TRUE(missing.empty()) << "first missing glyph U+" << std::hex
                               << (missing.empty() ? 0 : missing[0]);
}

TEST(OverlayFiles, NothingIsWrittenToTheWorkingDirectory) {
  // ImGui saves imgui.ini by default (on shutdown at the latest); the overlay turns it off.
  const std::filesystem::path directory =
      std::filesystem::temp_directory_path() / ("gimbal-cwd-" + std::to_string(getpid()));
  std::filesystem::create_directories(directory);
  const std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(directory);
  {
    std::string error;
    auto renderer = HeadlessRenderer::create(backends::Backend::OSMesa, error);
    ASSERT_NE(renderer, nullptr) << error;
    EXPECT_EQ(
        renderer->render(test::fullScene(), kWidth, kHeight, {}, &test::testPanels(), error).width,
        kWidth)
        << error;
  }
  std::filesystem::current_path(previous);
  EXPECT_TRUE(std::filesystem::is_empty(directory));
  std::filesystem::remove_all(directory);
}

TEST(OverlayFont, MissingFontIsAClearError) {
  std::string error;
  OverlayOptions options;
  options.fontPath = "/nonexistent/DejaVuSans.ttf";
  EXPECT_EQ(HeadlessRenderer::create(backends::Backend::OSMesa, error, options), nullptr);
  EXPECT_NE(error.find("/nonexistent/DejaVuSans.ttf"), std::string::npos) << error;
  EXPECT_NE(error.find("fonts-dejavu-core"), std::string::npos) << error;
}

}  // namespace
}  // namespace gimbal::render
