#include "render/gif.hpp"

#include <gif_lib.h>
#include <libimagequant.h>

#include <algorithm>
#include <cmath>

namespace gimbal::render {

namespace {

constexpr int kUnchanged = 255;  // the palette index of a pixel the frame leaves as it was

struct Rect {
  int x = 0, y = 0, width = 1, height = 1;
};

// The rectangle around the pixels of `frame` that are not kUnchanged; 1×1 when there are none
// (a GIF frame has at least one pixel).
Rect changedRect(const std::vector<GifByteType>& frame, int width, int height) {
  int left = width, right = -1, top = height, bottom = -1;
  for (int y = 0; y < height; ++y) {
    const GifByteType* row = &frame[static_cast<std::size_t>(y) * width];
    int x0 = 0;
    while (x0 < width && row[x0] == kUnchanged) ++x0;
    if (x0 == width) continue;
    int x1 = width - 1;
    while (row[x1] == kUnchanged) --x1;
    top = std::min(top, y);
    bottom = y;
    left = std::min(left, x0);
    right = std::max(right, x1);
  }
  if (bottom < 0) return {};
  return {left, top, right - left + 1, bottom - top + 1};
}

// Each colour's nearest palette entry (no dithering: the same colour always gets the same
// index), found once and kept in a table of every 24-bit colour: the frames of a sweep share
// most of their colours, so the search runs once per colour, not once per pixel.
class NearestColour {
 public:
  explicit NearestColour(const liq_palette& palette)
      : palette_(palette), table_(std::size_t{1} << 24, kUnchanged) {}
  GifByteType of(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    GifByteType& index = table_[std::size_t{r} << 16 | std::size_t{g} << 8 | b];
    if (index == kUnchanged) index = search(r, g, b);
    return index;
  }

 private:
  GifByteType search(int r, int g, int b) const {
    int best = 0, bestDistance = 1 << 30;
    for (unsigned i = 0; i < palette_.count; ++i) {
      const liq_color& c = palette_.entries[i];
      const int dr = c.r - r, dg = c.g - g, db = c.b - b;
      const int distance = dr * dr + dg * dg + db * db;
      if (distance < bestDistance) best = static_cast<int>(i), bestDistance = distance;
    }
    return static_cast<GifByteType>(best);
  }
  const liq_palette& palette_;
  std::vector<GifByteType> table_;  // kUnchanged: not looked up yet
};

int appendBytes(GifFileType* gif, const GifByteType* data, int length) {
  static_cast<std::string*>(gif->UserData)
      ->append(reinterpret_cast<const char*>(data), static_cast<std::size_t>(length));
  return length;
}

void check(int status, GifFileType* gif, const char* what) {
  if (status != GIF_OK) {
    throw GifError(std::string("GIF encoding failed (") + what +
                   "): " + GifErrorString(gif->Error));
  }
}

}  // namespace

struct GifEncoder::Quantizer {
  liq_attr* attr = liq_attr_create();
  liq_histogram* histogram = nullptr;
  ~Quantizer() {
    if (histogram) liq_histogram_destroy(histogram);
    if (attr) liq_attr_destroy(attr);
  }
};

GifEncoder::GifEncoder() : quantizer_(std::make_unique<Quantizer>()) {
  if (!quantizer_->attr) throw GifError("GIF encoding failed: libimagequant has no memory");
  // 255 colours: the last index is the transparent one, for the pixels a frame leaves as
  // they were, whose long runs the LZW coder packs into little.
  liq_set_max_colors(quantizer_->attr, kUnchanged);
  // The fastest palette search: on a 90-frame 640×360 gunner sweep with its panels it takes
  // the GIF from 1.4 to 1.0 times the PNG frames' time, and its worst frame from 43.0 to
  // 41.9 dB PSNR (README, Animations).
  liq_set_speed(quantizer_->attr, 10);
  quantizer_->histogram = liq_histogram_create(quantizer_->attr);
  if (!quantizer_->histogram) throw GifError("GIF encoding failed: libimagequant has no memory");
}

GifEncoder::~GifEncoder() = default;

void GifEncoder::add(Image frame) {
  if (frame.width <= 0 || frame.height <= 0 ||
      frame.rgba.size() != static_cast<std::size_t>(frame.width) * frame.height * 4) {
    throw GifError("GIF encoding failed: an empty or inconsistent frame");
  }
  if (!frames_.empty() && (frame.width != frames_[0].width || frame.height != frames_[0].height)) {
    throw GifError("GIF encoding failed: a frame of another size than the first");
  }
  liq_image* image =
      liq_image_create_rgba(quantizer_->attr, frame.rgba.data(), frame.width, frame.height, 0);
  const liq_error added =
      image ? liq_histogram_add_image(quantizer_->histogram, quantizer_->attr, image)
            : LIQ_OUT_OF_MEMORY;
  if (image) liq_image_destroy(image);
  if (added != LIQ_OK) throw GifError("GIF encoding failed: libimagequant refused a frame");
  frames_.push_back(std::move(frame));
}

int gifFrameDelay(int i, int fps) {
  const auto start = [fps](int frame) {
    return static_cast<int>(std::lround(100.0 * frame / fps));
  };
  return start(i + 1) - start(i);
}

std::string GifEncoder::encode(const GifOptions& options) {
  if (frames_.empty()) throw GifError("GIF encoding failed: no frames");
  if (options.fps < 1 || options.fps > kMaxGifFps) {
    throw GifError("GIF encoding failed: fps must be within 1.." + std::to_string(kMaxGifFps));
  }
  liq_result* result = nullptr;
  if (liq_histogram_quantize(quantizer_->histogram, quantizer_->attr, &result) != LIQ_OK) {
    throw GifError("GIF encoding failed: libimagequant found no palette");
  }
  const std::unique_ptr<liq_result, void (*)(liq_result*)> owned(result, liq_result_destroy);
  const liq_palette* palette = liq_get_palette(result);

  // GIF palettes have 2^k entries: the rest stay black and unused.
  const std::unique_ptr<ColorMapObject, void (*)(ColorMapObject*)> colours(
      GifMakeMapObject(256, nullptr), GifFreeMapObject);
  for (unsigned i = 0; i < palette->count; ++i) {
    colours->Colors[i] = {palette->entries[i].r, palette->entries[i].g, palette->entries[i].b};
  }

  const int width = frames_[0].width, height = frames_[0].height;
  std::string bytes;
  int error = 0;
  GifFileType* gif = EGifOpen(&bytes, appendBytes, &error);
  if (!gif) throw GifError(std::string("GIF encoding failed: ") + GifErrorString(error));
  const auto close = [&gif] {
    int ignored = 0;
    if (gif) EGifCloseFile(gif, &ignored);
    gif = nullptr;
  };
  try {
    EGifSetGifVersion(gif, true);
    check(EGifPutScreenDesc(gif, width, height, 8, 0, colours.get()), gif, "screen");
    if (options.loop) {
      // Netscape's application extension: loop count 0, forever.
      const GifByteType loop[] = {1, 0, 0};
      check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), gif, "loop");
      check(EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0"), gif, "loop");
      check(EGifPutExtensionBlock(gif, 3, loop), gif, "loop");
      check(EGifPutExtensionTrailer(gif), gif, "loop");
    }
    NearestColour nearest(*palette);
    // What a viewer shows so far, as palette indices; each frame writes only the pixels that
    // differ from it, and leaves the others kUnchanged (transparent).
    std::vector<GifByteType> shown, indices(static_cast<std::size_t>(width) * height);
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const std::vector<std::uint8_t>& rgba = frames_[i].rgba;
      for (std::size_t p = 0; p < indices.size(); ++p) {
        indices[p] = nearest.of(rgba[4 * p], rgba[4 * p + 1], rgba[4 * p + 2]);
      }
      frames_[i] = Image{};  // its pixels are indices now
      const bool first = shown.empty();
      if (first) {
        shown = indices;
      } else {
        for (std::size_t p = 0; p < indices.size(); ++p) {
          if (shown[p] == indices[p]) {
            indices[p] = kUnchanged;
          } else {
            shown[p] = indices[p];
          }
        }
      }

      GraphicsControlBlock control{};
      control.DisposalMode = DISPOSE_DO_NOT;  // the next frame paints over this one
      control.DelayTime = gifFrameDelay(static_cast<int>(i), options.fps);
      control.TransparentColor = first ? NO_TRANSPARENT_COLOR : kUnchanged;
      GifByteType extension[4];
      EGifGCBToExtension(&control, extension);
      check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, extension), gif, "delay");

      const Rect r = first ? Rect{0, 0, width, height} : changedRect(indices, width, height);
      check(EGifPutImageDesc(gif, r.x, r.y, r.width, r.height, false, nullptr), gif, "frame");
      for (int y = r.y; y < r.y + r.height; ++y) {
        check(EGifPutLine(gif, &indices[static_cast<std::size_t>(y) * width + r.x], r.width), gif,
              "pixels");
      }
    }
    const int closed = EGifCloseFile(gif, &error);  // which frees it, even when it fails
    gif = nullptr;
    if (closed != GIF_OK) {
      throw GifError(std::string("GIF encoding failed (end): ") + GifErrorString(error));
    }
  } catch (...) {
    close();
    throw;
  }
  frames_.clear();
  return bytes;
}

}  // namespace gimbal::render
