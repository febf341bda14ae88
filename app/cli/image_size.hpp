// The size of an image or window a command may ask for: from the smallest that still shows
// a scene to the largest framebuffer llvmpipe allocates.
#pragma once

#include <string>

#include "cli/errors.hpp"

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

}  // namespace gimbal::cli
