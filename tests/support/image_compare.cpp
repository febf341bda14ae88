#include "image_compare.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace gimbal::test {

RgbaImage loadPng(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) throw std::runtime_error("cannot load " + path + ": " + stbi_failure_reason());
  RgbaImage image{w, h,
                  std::vector<std::uint8_t>(data, data + static_cast<std::size_t>(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

ImageDifference compareImages(const RgbaImage& a, const RgbaImage& b) {
  ImageDifference d;
  d.sameSize = a.width == b.width && a.height == b.height;
  if (!d.sameSize) return d;
  double sum = 0;
  for (std::size_t p = 0; p < a.rgba.size(); p += 4) {
    bool differs = false;
    for (std::size_t c = 0; c < 4; ++c) {
      const int diff = std::abs(int(a.rgba[p + c]) - int(b.rgba[p + c]));
      d.maxChannel = std::max(d.maxChannel, diff);
      sum += diff;
      differs = differs || diff != 0;
    }
    d.pixelsDiffering += differs;
  }
  d.meanChannel = a.rgba.empty() ? 0.0 : sum / a.rgba.size();
  return d;
}

void writeDiffPng(const RgbaImage& a, const RgbaImage& b, const std::string& path) {
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(a.width) * a.height);
  for (std::size_t i = 0; i < grey.size(); ++i) {
    int diff = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      diff = std::max(diff, std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])));
    }
    grey[i] = static_cast<std::uint8_t>(std::min(255, diff * 4));
  }
  stbi_write_png(path.c_str(), a.width, a.height, 1, grey.data(), a.width);
}

}  // namespace gimbal::test
