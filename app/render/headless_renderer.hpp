// One-call headless rendering for `gimbal-lab snapshot` and sweeps: a headless context, the
// renderer, the overlay and one framebuffer, reused from frame to frame.
//
//   std::string error;
//   auto renderer = HeadlessRenderer::create(backends::Backend::Auto, error);
//   if (!renderer) { /* print error, exit */ }
//   std::function<void()> panels = [&] { /* ImGui::Begin ... */ };
//   Image image = renderer->render(scene, 1280, 720, &panels, error);  // nullptr: no panels
//   if (image.width == 0 || !writePng(image, "out.png", error)) { /* print error */ }
//
// ImGui keeps window state (position, size, collapsed) from render to render, as a window
// would. For sweep frames to equal single snapshots, panel code should place and size its
// windows itself (SetNextWindowPos with ImGuiCond_Always, ImGuiWindowFlags_AlwaysAutoResize).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "backends/gl_context.hpp"
#include "render/framebuffer.hpp"
#include "render/image.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"

namespace gimbal::render {

class HeadlessRenderer {
 public:
  // Null with `error` naming each backend tried and why when no context can be made, or
  // the shader/font error.
  static std::unique_ptr<HeadlessRenderer> create(
      backends::Backend backend, std::string& error, const OverlayOptions& overlay = {},
      const backends::HeadlessLibraries& libraries = {});
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  // Draws `scene`, its labels and, if `panels` is not null, the ImGui panel code it runs,
  // into a width×height image (rows top-down). Renders are byte-identical for equal input.
  // Returns an empty image (width 0) with `error` if the size is not supported or GL
  // reported an error.
  // The scene fills `viewport` of the image (the whole image when empty).
  Image render(const scene::Scene& scene, int width, int height, scene::Viewport viewport,
               const std::function<void()>* panels, std::string& error);

  // A frame drawn by `draw` into a width×height framebuffer with this renderer and overlay
  // (the frame composer's, frame/frame_composer.hpp), read back: render() in general form.
  using DrawFrame = std::function<void(Renderer& renderer, Overlay& overlay, Framebuffer& target)>;
  Image renderFrame(int width, int height, const DrawFrame& draw, std::string& error);

  // Labels on dark boxes, as the high-contrast theme draws them.
  void setBoxedLabels(bool boxed) { boxedLabels_ = boxed; }

  const char* backendName() const { return context_->name(); }   // "OSMesa" or "EGL"
  const std::string& glRenderer() const { return glRenderer_; }  // e.g. "llvmpipe (...)"

 private:
  HeadlessRenderer() = default;

  std::unique_ptr<backends::GlContext> context_;  // declared first: destroyed last
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<Overlay> overlay_;
  std::unique_ptr<Framebuffer> framebuffer_;
  std::string glRenderer_;
  bool boxedLabels_ = false;
};

}  // namespace gimbal::render
