// The framebuffer the app owns: a multisampled colour+depth target that the scene draws
// into, resolved into a single-sample one that the overlay (labels and panels, which
// anti-alias themselves) then draws on, once a pixel, and that is read back or blitted.
// (With 0 samples the target is single-sampled, the overlay draws on it too and the resolve
// is a copy.) Only the scene's region of the multisampled target is ever cleared, resolved,
// kept or restored: the samples beside it (under the panels) cost nothing a frame. Needs a
// current GL context for its whole life.
#pragma once

#include <cstdint>
#include <vector>

#include "render/image.hpp"
#include "scene/camera.hpp"

namespace gimbal::render {

class Framebuffer {
 public:
  // A fixed sample count, so snapshots are reproducible across machines and runs.
  static constexpr int kSamples = 4;

  // `samples` per pixel; 0 for a single-sampled target (the window's moving frames).
  explicit Framebuffer(int samples = kSamples) : samples_(samples) {}
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // (Re)allocates the storage when the size changes; cheap when it does not. Returns false
  // with `error` if GL rejects the size (e.g. above GL_MAX_RENDERBUFFER_SIZE).
  bool resize(int width, int height, std::string& error);
  // Binds the multisampled target for drawing and sets the viewport to cover it.
  void bind() const;
  // Resolves what was drawn into the multisampled target and binds the single-sampled one
  // for what follows (the overlay); read() and blitToScreen() then take it as it is, until
  // bind() again.
  void bindSingleSampled() const;
  // Binds it and clears colour (to black) and depth: the whole target, or only `region`
  // (top-left origin, as a scene viewport), the one part of it that the scene then draws in.
  // Outside it the frame is black until the overlay draws there.
  void clear() const;
  void clear(const scene::Viewport& region) const;
  // Resolves the samples and reads the pixels back, top row first.
  Image read() const;
  // Resolves and copies the pixels to the default framebuffer (the window).
  void blitToScreen(int screenWidth, int screenHeight) const;

  // Keeps the frame's scene, once drawn, tagged with `tag` (every input of its drawing):
  // the resolve that follows (unless bind() comes first) copies it aside, single-sampled.
  // A later frame with the same tag calls reuseScene() instead of drawing, and its resolve
  // copies the scene back. The window draws several frames after each event while only the
  // panels settle; each then costs a copy instead of the scene at 4x. Single-sampled
  // targets keep nothing.
  void keepScene(std::vector<std::uint32_t> tag);
  // Whether the kept scene has this tag; if so the frame's scene is that one (and nothing
  // need be drawn into the multisampled target).
  bool reuseScene(const std::vector<std::uint32_t>& tag) const;

  // Keeps a copy of the multisampled colour and depth samples, tagged with `tag` (the
  // inputs that determined them), so a later frame that would draw the same samples can copy
  // them back instead. The copy costs as much memory again (32 bytes a pixel), so above
  // kMaxSavedPixels nothing is kept; resize() drops it. OpenGL ES 3.0 (WebGL2) cannot blit
  // into a multisampled framebuffer, so there nothing is ever kept.
#ifdef __EMSCRIPTEN__
  static constexpr long kMaxSavedPixels = 0;
#else
  static constexpr long kMaxSavedPixels = 3840L * 2160L;  // 4K UHD: 265 MB kept
#endif
  void saveSamples(std::vector<std::uint32_t> tag);
  // The tag of the saved samples; empty when nothing is saved.
  const std::vector<std::uint32_t>& savedTag() const { return savedTag_; }
  // Copies the saved samples back into the multisampled target and binds it. Needs a saved
  // copy (savedTag() not empty).
  void restoreSamples() const;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  // A rectangle in GL's bottom-left coordinates, clipped to the target.
  struct Rect {
    int x = 0, y = 0, width = 0, height = 0;
  };
  void resolve() const;
  void release();
  void releaseSaved();

  int samples_;
  int width_ = 0, height_ = 0;
  mutable bool resolved_ = false;           // bindSingleSampled() since the last bind()
  mutable Rect region_;                     // what the last clear() cleared: the samples in use
  Rect savedRegion_;                        // the region of the saved samples
  mutable bool reused_ = false;             // reuseScene() since the last bind(): resolve copies it
  unsigned sceneFbo_ = 0, sceneColor_ = 0;  // the kept scene, resolved
  mutable Rect sceneRegion_;
  mutable std::vector<std::uint32_t> sceneTag_;    // empty: nothing kept
  mutable std::vector<std::uint32_t> pendingTag_;  // keepScene() since the last resolve
  unsigned msaaFbo_ = 0, msaaColor_ = 0, msaaDepth_ = 0;
  unsigned resolveFbo_ = 0, resolveColor_ = 0;
  unsigned savedFbo_ = 0, savedColor_ = 0, savedDepth_ = 0;  // saveSamples(), made on first use
  std::vector<std::uint32_t> savedTag_;                      // empty: nothing saved
};

}  // namespace gimbal::render
