// PNG images for the image tests: load, compare per channel, and write a diff to look at.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gimbal::test {

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // rows top-down

  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

// Throws std::runtime_error naming the file if it cannot be read or decoded.
RgbaImage loadPng(const std::string& path);

struct ImageDifference {
  bool sameSize = false;
  int maxChannel = 0;      // the largest |a − b| over all pixels and channels
  double meanChannel = 0;  // the mean |a − b| over all pixels and channels
  std::size_t pixelsDiffering = 0;
};
ImageDifference compareImages(const RgbaImage& a, const RgbaImage& b);

// A grey image of |a − b| (amplified ×4, so small differences are visible); sizes must match.
void writeDiffPng(const RgbaImage& a, const RgbaImage& b, const std::string& path);

}  // namespace gimbal::test
