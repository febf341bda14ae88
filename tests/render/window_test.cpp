// The GLFW window backend (run under xvfb-run by ctest): the same renderer and overlay,
// driven by ImGui's GLFW input backend, give the same pixels as headless OSMesa (rendered
// by render_peer in its own process: libGL and OSMesa must not share one).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "backends/gl_context.hpp"
#include "render/framebuffer.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"
#include "test_scene.hpp"

namespace gimbal::render {
namespace {

std::vector<std::uint8_t> headlessBytes() {
  const std::string out =
      (std::filesystem::temp_directory_path() / "gimbal-window-peer.rgba").string();
  const std::string command =
      std::string(RENDER_PEER) + " osmesa libOSMesa.so.8 libEGL.so.1 " + out + " > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(out, std::ios::binary);
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
  std::filesystem::remove(out);
  return bytes;
}

TEST(WindowBackend, DrawsTheSamePixelsAsHeadless) {
  const std::vector<std::uint8_t> expected = headlessBytes();
  std::string error;
  auto window = backends::createWindow(test::kWidth, test::kHeight, "render test", error);
  ASSERT_NE(window, nullptr) << error;
  EXPECT_STREQ(window->name(), "GLFW");
  int width = 0, height = 0;
  window->framebufferSize(width, height);
  ASSERT_EQ(width, test::kWidth);
  ASSERT_EQ(height, test::kHeight);

  auto renderer = Renderer::create(error);
  ASSERT_NE(renderer, nullptr) << error;
  OverlayOptions options;
  options.window = window->handle();
  auto overlay = Overlay::create(options, error);
  ASSERT_NE(overlay, nullptr) << error;
  Framebuffer framebuffer;
  ASSERT_TRUE(framebuffer.resize(width, height, error)) << error;

  const scene::Scene scene = test::fullScene();
  Image image;
  // Three frames, as HeadlessRenderer settles ImGui; each one drawn and shown.
  for (int frame = 0; frame < 3; ++frame) {
    window->pollEvents();
    renderer->draw(scene, framebuffer, {0, 0, width, height});
    overlay->beginFrame(width, height);
    test::testPanels()();
    overlay->drawLabels(scene, {0, 0, width, height});
    framebuffer.bindSingleSampled();  // as HeadlessRenderer: the overlay after the resolve
    overlay->endFrame();
    image = framebuffer.read();
    framebuffer.blitToScreen(width, height);
    window->swapBuffers();
  }
  EXPECT_EQ(image.rgba.size(), expected.size());
  EXPECT_TRUE(image.rgba == expected) << "the window and OSMesa images differ";
  overlay.reset();  // its GL objects go while the context lives
  renderer.reset();
}

}  // namespace
}  // namespace gimbal::render
