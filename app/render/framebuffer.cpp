#include "render/framebuffer.hpp"

#include <algorithm>
#include <cstring>

#include "render/gl.hpp"

namespace gimbal::render {

Framebuffer::~Framebuffer() { release(); }

namespace {

// A framebuffer with `samples`-sample RGBA8 colour and 24-bit depth renderbuffers; returns
// its completeness status.
GLenum createMultisampled(int width, int height, int samples, unsigned& fbo, unsigned& color,
                          unsigned& depth) {
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  return glCheckFramebufferStatus(GL_FRAMEBUFFER);
}

// Copies `mask`'s buffers in one rectangle, the same on both sides, between two
// framebuffers of equal size: a copy when their sample counts agree (Mesa does it as a
// memory copy), a resolve from a multisampled one (OpenGL ES 3.0, WebGL2, resolves no other
// rectangle).
void copyRect(unsigned from, unsigned to, int x, int y, int width, int height, GLbitfield mask) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to);
  glDisable(GL_SCISSOR_TEST);  // the one fragment test a blit obeys
  glBlitFramebuffer(x, y, x + width, y + height, x, y, x + width, y + height, mask, GL_NEAREST);
}

// A framebuffer with a single-sampled RGBA8 colour renderbuffer; its completeness status.
GLenum createSingleSampled(int width, int height, unsigned& fbo, unsigned& color) {
  glGenRenderbuffers(1, &color);
  glBindRenderbuffer(GL_RENDERBUFFER, color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
  return glCheckFramebufferStatus(GL_FRAMEBUFFER);
}

}  // namespace

void Framebuffer::release() {
  releaseSaved();
  glDeleteFramebuffers(1, &msaaFbo_);
  glDeleteFramebuffers(1, &resolveFbo_);
  glDeleteFramebuffers(1, &sceneFbo_);
  glDeleteRenderbuffers(1, &msaaColor_);
  glDeleteRenderbuffers(1, &msaaDepth_);
  glDeleteRenderbuffers(1, &resolveColor_);
  glDeleteRenderbuffers(1, &sceneColor_);
  msaaFbo_ = resolveFbo_ = sceneFbo_ = msaaColor_ = msaaDepth_ = resolveColor_ = sceneColor_ = 0;
  sceneTag_.clear();
  pendingTag_.clear();
  reused_ = false;
  width_ = height_ = 0;
}

bool Framebuffer::resize(int width, int height, std::string& error) {
  if (width == width_ && height == height_ && msaaFbo_ != 0) return true;
  release();
  resolved_ = false;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
    error = "framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
            " is outside 1.." + std::to_string(maxSize);
    return false;
  }
  const GLenum msaaStatus =
      createMultisampled(width, height, samples_, msaaFbo_, msaaColor_, msaaDepth_);

  const GLenum resolveStatus = createSingleSampled(width, height, resolveFbo_, resolveColor_);
  const GLenum sceneStatus = samples_ == 0
                                 ? GL_FRAMEBUFFER_COMPLETE
                                 : createSingleSampled(width, height, sceneFbo_, sceneColor_);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (msaaStatus != GL_FRAMEBUFFER_COMPLETE || resolveStatus != GL_FRAMEBUFFER_COMPLETE ||
      sceneStatus != GL_FRAMEBUFFER_COMPLETE) {
    release();
    error = "the " + std::to_string(samples_) + "x multisampled framebuffer is incomplete";
    return false;
  }
  width_ = width;
  height_ = height;
  region_ = {0, 0, width, height};
  return true;
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo_);
  glViewport(0, 0, width_, height_);
  resolved_ = false;
  reused_ = false;
  pendingTag_.clear();  // what is drawn from here on is not the scene keepScene() named
}

void Framebuffer::keepScene(std::vector<std::uint32_t> tag) {
  if (samples_ != 0) pendingTag_ = std::move(tag);
}

bool Framebuffer::reuseScene(const std::vector<std::uint32_t>& tag) const {
  if (samples_ == 0 || sceneTag_.empty() || tag != sceneTag_) return false;
  region_ = sceneRegion_;
  resolved_ = false;
  reused_ = true;
  return true;
}

void Framebuffer::bindSingleSampled() const {
  if (samples_ == 0) return;  // the target is single-sampled already: drawn on as it is
  resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
  glViewport(0, 0, width_, height_);
  resolved_ = true;
}

void Framebuffer::clear() const { clear({0, 0, width_, height_}); }

void Framebuffer::clear(const scene::Viewport& region) const {
  bind();
  const int x0 = std::clamp(region.x, 0, width_),
            x1 = std::clamp(region.x + region.width, 0, width_);
  const int top = std::clamp(region.y, 0, height_),
            bottom = std::clamp(region.y + region.height, 0, height_);
  // A single-sampled target is the one the overlay draws on too: all of it is cleared and
  // copied, so that nothing of the frame before shows through the panels.
  region_ = samples_ == 0 ? Rect{0, 0, width_, height_}
                          : Rect{x0, height_ - bottom, x1 - x0, bottom - top};
  glEnable(GL_SCISSOR_TEST);
  glScissor(region_.x, region_.y, region_.width, region_.height);
  glClearColor(0, 0, 0, 1);  // and depth to 1, the clear depth nothing here changes
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

void Framebuffer::resolve() const {
  const Rect& r = region_;
  if (samples_ != 0 && (r.width != width_ || r.height != height_)) {
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 1);  // beside the region: black, as a whole clear would leave it
    glClear(GL_COLOR_BUFFER_BIT);
  }
  if (reused_) {
    copyRect(sceneFbo_, resolveFbo_, r.x, r.y, r.width, r.height, GL_COLOR_BUFFER_BIT);
    return;
  }
  copyRect(msaaFbo_, resolveFbo_, r.x, r.y, r.width, r.height, GL_COLOR_BUFFER_BIT);
  if (!pendingTag_.empty()) {
    copyRect(resolveFbo_, sceneFbo_, r.x, r.y, r.width, r.height, GL_COLOR_BUFFER_BIT);
    sceneRegion_ = r;
    sceneTag_ = std::move(pendingTag_);
    pendingTag_.clear();
  }
}

Image Framebuffer::read() const {
  if (!resolved_) resolve();
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgba.resize(static_cast<std::size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  // GL rows run bottom-up; images and PNGs run top-down.
  const std::size_t rowBytes = static_cast<std::size_t>(width_) * 4;
  std::vector<std::uint8_t> row(rowBytes);
  for (int y = 0; y < height_ / 2; ++y) {
    std::uint8_t* top = &image.rgba[y * rowBytes];
    std::uint8_t* bottom = &image.rgba[(height_ - 1 - y) * rowBytes];
    std::memcpy(row.data(), top, rowBytes);
    std::memcpy(top, bottom, rowBytes);
    std::memcpy(bottom, row.data(), rowBytes);
  }
  return image;
}

void Framebuffer::releaseSaved() {
  glDeleteFramebuffers(1, &savedFbo_);
  glDeleteRenderbuffers(1, &savedColor_);
  glDeleteRenderbuffers(1, &savedDepth_);
  savedFbo_ = savedColor_ = savedDepth_ = 0;
  savedTag_.clear();
}

void Framebuffer::saveSamples(std::vector<std::uint32_t> tag) {
  if (static_cast<long>(width_) * height_ > kMaxSavedPixels) return;
  if (savedFbo_ == 0 && createMultisampled(width_, height_, samples_, savedFbo_, savedColor_,
                                           savedDepth_) != GL_FRAMEBUFFER_COMPLETE) {
    releaseSaved();  // the formats made msaaFbo_ complete, so only lack of memory gets here
  } else {
    copyRect(msaaFbo_, savedFbo_, region_.x, region_.y, region_.width, region_.height,
             GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    savedRegion_ = region_;
    savedTag_ = std::move(tag);
  }
  bind();
}

void Framebuffer::restoreSamples() const {
  const Rect& r = savedRegion_;
  copyRect(savedFbo_, msaaFbo_, r.x, r.y, r.width, r.height,
           GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  bind();
  region_ = savedRegion_;
}

void Framebuffer::blitToScreen(int screenWidth, int screenHeight) const {
  if (!resolved_) resolve();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, screenWidth, screenHeight, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace gimbal::render
