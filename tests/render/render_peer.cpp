// Renders test::fullScene() with its panel in a fresh process, for the tests that need a
// second headless backend (OSMesa and EGL cannot share a process, see gl_context.cpp).
// Usage: render_peer auto|osmesa|egl OSMESA_LIBRARY EGL_LIBRARY OUT.rgba
// Writes the raw RGBA bytes to OUT.rgba and prints the backend's name.
#include <cstdio>
#include <fstream>

#include "render/headless_renderer.hpp"
#include "test_scene.hpp"

int main(int argc, char** argv) {
  using namespace gimbal;
  backends::Backend backend;
  if (argc != 5 || !backends::parseBackend(argv[1], backend)) {
    std::fprintf(stderr,
                 "usage: render_peer auto|osmesa|egl OSMESA_LIBRARY EGL_LIBRARY OUT.rgba\n");
    return 2;
  }
  backends::HeadlessLibraries libraries;
  libraries.osmesa = argv[2];
  libraries.egl = argv[3];
  std::string error;
  auto renderer = render::HeadlessRenderer::create(backend, error, {}, libraries);
  if (!renderer) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const render::Image image =
      renderer->render(render::test::fullScene(), render::test::kWidth, render::test::kHeight, {},
                       &render::test::testPanels(), error);
  std::ofstream out(argv[4], std::ios::binary);
  out.write(reinterpret_cast<const char*>(image.rgba.data()),
            static_cast<std::streamsize>(image.rgba.size()));
  if (image.rgba.empty() || !out.flush()) {
    std::fprintf(stderr, "render_peer: %s\n",
                 error.empty() ? "cannot write output" : error.c_str());
    return 1;
  }
  std::printf("%s\n", renderer->backendName());
  return 0;
}
