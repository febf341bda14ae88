// Animated GIFs read back with giflib for the tests: each frame composed as a viewer shows it
// (a frame's rectangle over the frame before, its transparent pixels left as they were).
#pragma once

#include <string>
#include <vector>

#include "image_compare.hpp"

namespace gimbal::test {

struct DecodedGif {
  int width = 0, height = 0;
  bool loops = false;       // Netscape's loop extension: plays forever
  std::vector<int> delays;  // each frame's, 1/100 s
  std::vector<RgbaImage> frames;
};

// Throws std::runtime_error naming the file if giflib cannot read it.
DecodedGif decodeGif(const std::string& path);

// The peak signal-to-noise ratio of b against a over R, G and B, dB; ∞ when they agree.
double psnr(const RgbaImage& a, const RgbaImage& b);

}  // namespace gimbal::test
