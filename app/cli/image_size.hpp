// The size of an image or window a command may ask for: from the smallest that still shows
// a scene to the largest framebuffer llvmpipe allocates; and its font scale.
#pragma once

#include <optional>
#include <string>

#include "cli/errors.hpp"
#include "window/layout.hpp"

namespace gimbal::cli {

inline constexpr int kMinImageSize = 16;
inline constexpr int kMaxImageSize = 8192;

// UsageError unless `size` (a --width or --height) is within the limits.
inline void checkImageSize(int size) {
  if (size < kMinImageSize || size > kMaxImageSize) {
    throw UsageError("--width and --height must be within " + std::to_string(kMinImageSize) + ".." +
                     std::to_string(kMaxImageSize) + ", got " + std::to_string(size));
  }
}

// UsageError unless `scale` (a --scale) is unset or within the window's font scales.
inline void checkFontScale(const std::optional<float>& scale) {
  if (scale && !(*scale >= window::kMinFontScale && *scale <= window::kMaxFontScale)) {
    throw UsageError("--scale must be within 0.5..3");
  }
}

}  // namespace gimbal::cli
