// The platform's floor for a snapshot, the benchmark's yardstick: a process that does only
// what any snapshot must, through the same code: the same headless context (OSMesa first),
// the same framebuffer (4x multisampled, or with SAMPLES 0 single-sampled: the bare floor of
// a context that clears, reads back and writes), cleared instead of drawn, read back and
// written as PNG the same way, FRAMES times (a sweep's floor).
//   gimbal-snapshot-floor OUT_PREFIX WIDTH HEIGHT FRAMES [SAMPLES]
#include <iostream>
#include <string>

#include "backends/gl_context.hpp"
#include "render/framebuffer.hpp"
#include "render/image.hpp"

int main(int argc, char** argv) {
  using namespace gimbal;
  if (argc != 5 && argc != 6) {
    std::cerr << "usage: gimbal-snapshot-floor OUT_PREFIX WIDTH HEIGHT FRAMES [SAMPLES]\n";
    return 2;
  }
  const std::string prefix = argv[1];
  const int width = std::stoi(argv[2]), height = std::stoi(argv[3]), frames = std::stoi(argv[4]);
  std::string error;
  const auto context = backends::createHeadless(backends::Backend::Auto, error);
  render::Framebuffer framebuffer(argc == 6 ? std::stoi(argv[5]) : render::Framebuffer::kSamples);
  if (!context || !framebuffer.resize(width, height, error)) {
    std::cerr << "gimbal-snapshot-floor: " << error << '\n';
    return 1;
  }
  for (int i = 0; i < frames; ++i) {
    framebuffer.clear();
    if (!render::writePng(framebuffer.read(), prefix + std::to_string(i) + ".png", error)) {
      std::cerr << "gimbal-snapshot-floor: " << error << '\n';
      return 1;
    }
  }
  return 0;
}
