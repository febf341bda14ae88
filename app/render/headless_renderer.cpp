#include "render/headless_renderer.hpp"

#include <cstdio>

#include "render/gl.hpp"

namespace gimbal::render {

std::unique_ptr<HeadlessRenderer> HeadlessRenderer::create(
    backends::Backend backend, std::string& error, const OverlayOptions& overlay,
    const backends::HeadlessLibraries& libraries) {
  std::unique_ptr<HeadlessRenderer> headless(new HeadlessRenderer());
  headless->context_ = backends::createHeadless(backend, error, libraries);
  if (!headless->context_) return nullptr;
  headless->glRenderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  headless->renderer_ = Renderer::create(error);
  if (!headless->renderer_) return nullptr;
  headless->overlay_ = Overlay::create(overlay, error);
  if (!headless->overlay_) return nullptr;
  headless->framebuffer_ = std::make_unique<Framebuffer>();
  return headless;
}

HeadlessRenderer::~HeadlessRenderer() {
  // The GL objects below are deleted in this context, so it must be current.
  std::string ignored;
  if (context_) context_->activate(ignored);
  framebuffer_.reset();
  overlay_.reset();
  renderer_.reset();
}

Image HeadlessRenderer::render(const scene::Scene& scene, int width, int height,
                               scene::Viewport viewport, const std::function<void()>* panels,
                               std::string& error) {
  if (viewport.width <= 0 || viewport.height <= 0) viewport = {0, 0, width, height};
  const std::function<void()> noPanels = [] {};
  return renderFrame(
      width, height,
      [&](Renderer& renderer, Overlay& overlay, Framebuffer& target) {
        overlay.settle(width, height, panels ? *panels : noPanels);
        overlay.beginFrame(width, height);
        if (panels) (*panels)();
        renderer.draw(scene, target, viewport);
        overlay.drawLabels(scene, viewport, boxedLabels_);
        target.bindSingleSampled();
        overlay.endFrame();
      },
      error);
}

Image HeadlessRenderer::renderFrame(int width, int height, const DrawFrame& draw,
                                    std::string& error) {
  if (!context_->activate(error) || !framebuffer_->resize(width, height, error)) return {};
  draw(*renderer_, *overlay_, *framebuffer_);
  Image image = framebuffer_->read();
  // One check per frame: cheap, and it turns a silent GL mistake into a failed render.
  if (const GLenum glError = glGetError(); glError != GL_NO_ERROR) {
    char text[64];
    std::snprintf(text, sizeof text, "OpenGL error 0x%04X while rendering", glError);
    error = text;
    return {};
  }
  return image;
}

}  // namespace gimbal::render
