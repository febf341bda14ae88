#include "render/framebuffer.hpp"

#include <glad/gl.h>

#include <cstring>

namespace gimbal::render {

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() {
  glDeleteFramebuffers(1, &msaaFbo_);
  glDeleteFramebuffers(1, &resolveFbo_);
  glDeleteRenderbuffers(1, &msaaColor_);
  glDeleteRenderbuffers(1, &msaaDepth_);
  glDeleteRenderbuffers(1, &resolveColor_);
  msaaFbo_ = resolveFbo_ = msaaColor_ = msaaDepth_ = resolveColor_ = 0;
  width_ = height_ = 0;
}

bool Framebuffer::resize(int width, int height, std::string& error) {
  if (width == width_ && height == height_ && msaaFbo_ != 0) return true;
  release();
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
    error = "framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
            " is outside 1.." + std::to_string(maxSize);
    return false;
  }
  glGenRenderbuffers(1, &msaaColor_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaaColor_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &msaaDepth_);
  glBindRenderbuffer(GL_RENDERBUFFER, msaaDepth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &msaaFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaaColor_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaaDepth_);
  const GLenum msaaStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);

  glGenRenderbuffers(1, &resolveColor_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolveColor_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &resolveFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor_);
  const GLenum resolveStatus = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (msaaStatus != GL_FRAMEBUFFER_COMPLETE || resolveStatus != GL_FRAMEBUFFER_COMPLETE) {
    release();
    error = "the " + std::to_string(kSamples) + "x multisampled framebuffer is incomplete";
    return false;
  }
  width_ = width;
  height_ = height;
  return true;
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

Image Framebuffer::read() const {
  resolve();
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

void Framebuffer::blitToScreen(int screenWidth, int screenHeight) const {
  resolve();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, screenWidth, screenHeight, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace gimbal::render
