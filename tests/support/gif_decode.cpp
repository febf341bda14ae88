#include "gif_decode.hpp"

#include <gif_lib.h>

#include <cmath>
#include <stdexcept>

namespace gimbal::test {

DecodedGif decodeGif(const std::string& path) {
  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  if (!gif) throw std::runtime_error(path + ": " + GifErrorString(error));
  if (DGifSlurp(gif) != GIF_OK) throw std::runtime_error(path + ": " + GifErrorString(gif->Error));
  DecodedGif d;
  d.width = gif->SWidth;
  d.height = gif->SHeight;
  RgbaImage canvas{d.width, d.height,
                   std::vector<std::uint8_t>(static_cast<std::size_t>(d.width) * d.height * 4)};
  for (int i = 0; i < gif->ImageCount; ++i) {
    const SavedImage& image = gif->SavedImages[i];
    for (int e = 0; e < image.ExtensionBlockCount; ++e) {
      const ExtensionBlock& block = image.ExtensionBlocks[e];
      if (block.Function == APPLICATION_EXT_FUNC_CODE && block.ByteCount == 11 &&
          std::string(reinterpret_cast<const char*>(block.Bytes), 11) == "NETSCAPE2.0") {
        d.loops = true;
      }
    }
    GraphicsControlBlock control{};
    if (DGifSavedExtensionToGCB(gif, i, &control) != GIF_OK) {
      throw std::runtime_error(path + ": frame " + std::to_string(i) + " has no delay");
    }
    d.delays.push_back(control.DelayTime);
    const GifImageDesc& desc = image.ImageDesc;
    const ColorMapObject* map = desc.ColorMap ? desc.ColorMap : gif->SColorMap;
    for (int y = 0; y < desc.Height; ++y) {
      for (int x = 0; x < desc.Width; ++x) {
        const int index = image.RasterBits[y * desc.Width + x];
        if (index == control.TransparentColor) continue;  // left as the frame before had it
        const GifColorType c = map->Colors[index];
        std::uint8_t* p = &canvas.rgba[((desc.Top + y) * d.width + desc.Left + x) * 4];
        p[0] = c.Red, p[1] = c.Green, p[2] = c.Blue, p[3] = 255;
      }
    }
    d.frames.push_back(canvas);
  }
  DGifCloseFile(gif, &error);
  return d;
}

double psnr(const RgbaImage& a, const RgbaImage& b) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c, ++n) {
      const double d = double(a.rgba[i + c]) - double(b.rgba[i + c]);
      sum += d * d;
    }
  }
  return sum == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 * double(n) / sum);
}

}  // namespace gimbal::test
