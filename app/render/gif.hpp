// Animated GIFs of rendered frames, for slides and handouts: one palette for the whole
// animation (libimagequant, pngquant's library), so no colour flickers between frames; no
// dithering, so a pixel that does not change between two frames keeps its palette index and
// flat areas stay flat; and each frame after the first only the rectangle that changed
// (giflib), so a sweep whose panels stand still costs little.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace gimbal::render {

struct GifError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Browsers show a delay below 2/100 s as 10/100 s: 50 frames per second is the most a GIF
// plays at.
inline constexpr int kMaxGifFps = 50;

struct GifOptions {
  int fps = 25;      // 1..kMaxGifFps; each frame's delay is rounded to 1/100 s, the rounding
                     // carried to the next frame so that the whole keeps time
  bool loop = true;  // play forever; else once
};

// Frames are added one by one (each counts towards the palette as it comes) and encoded
// together once the palette is known.
class GifEncoder {
 public:
  GifEncoder();
  ~GifEncoder();
  GifEncoder(const GifEncoder&) = delete;
  GifEncoder& operator=(const GifEncoder&) = delete;

  // Every frame has the first one's size. Throws GifError.
  void add(Image frame);
  std::size_t frameCount() const { return frames_.size(); }
  // The GIF file's bytes. Throws GifError (no frames, or an encoder failure).
  std::string encode(const GifOptions& options);

 private:
  struct Quantizer;
  std::unique_ptr<Quantizer> quantizer_;
  std::vector<Image> frames_;
};

// The delay of frame `i` of an animation at `fps`, in hundredths of a second: the rounded
// times of consecutive frames' starts, so that n frames last n/fps seconds to 1/100 s.
int gifFrameDelay(int i, int fps);

}  // namespace gimbal::render
