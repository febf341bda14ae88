// The modes for CI and benchmarks: render N frames and save a screenshot, or time frames.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "labs/state_file.hpp"
#include "render/image.hpp"
#include "text/printable.hpp"
#include "window/window_app.hpp"

namespace gimbal::window {

int WindowApp::runFramesMode() {
  for (int i = 0; i < options_.frames; ++i) {
    window_->pollEvents();
    drawFrame();
  }
  std::string error;
  if (!render::writePng(framebuffer_->read(), options_.screenshot, error)) {
    std::cerr << "gimbal-lab: could not save the screenshot: " << printable(error) << '\n';
    return 1;
  }
  std::cout << "wrote " << options_.screenshot << " (" << framebuffer_->width() << "x"
            << framebuffer_->height() << ", " << options_.frames << " frames)\n";
  return 0;
}

int WindowApp::runBenchMode() {
  std::cout << timeFrames(options_.benchFrames) << std::flush;
  return 0;
}

// Runs of N frames: the state unchanged (what hovering or a settling frame costs; the
// renderer may reuse its saved samples); the sweep playing at 60 Hz steps (what dragging a
// slider costs: a new scene every frame), drawn as the window draws moving frames and again
// at full quality; and the floor: the same panels on a cleared framebuffer, no scene. Each
// line gives its median's ratio to the floor's.
std::string WindowApp::timeFrames(int frames) {
  const AppState before = state_;
  const bool wasPlaying = lab().playing();
  drawFrame();  // the first frame compiles shaders and uploads meshes: not a steady frame
  render::Renderer::finish();
  struct Run {
    const char* name;
    bool sweeping;
    std::optional<SceneQuality> quality;
  };
  const Run runs[] = {{"floor: panels only", false, SceneQuality::None},
                      {"state unchanged", false, std::nullopt},
                      {"sweep playing", true, std::nullopt},
                      {"sweep playing, full quality", true, SceneQuality::Still}};
  double floorMedian = 0.0;
  std::string lines;
  for (const Run& run : runs) {
    lab().setPlaying(state_, run.sweeping);
    std::vector<double> ms;
    ms.reserve(static_cast<std::size_t>(frames));
    for (int i = 0; i < frames; ++i) {
      const auto start = std::chrono::steady_clock::now();
      window_->pollEvents();
      if (run.sweeping) lab().step(state_, kAnimationFrameSeconds, {});
      drawFrame(run.quality);
      render::Renderer::finish();  // count the GPU's (llvmpipe's) work in the frame that caused it
      ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
    std::sort(ms.begin(), ms.end());
    const auto at = [&ms](double q) {
      return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * (ms.size() - 1) + 0.5))];
    };
    if (run.quality == SceneQuality::None) floorMedian = at(0.5);
    char line[280];
    std::snprintf(line, sizeof line,
                  "%d frames at %dx%d (%s, %s, panels %s, %s): median %.2f ms (%.1fx the floor), "
                  "p95 %.2f ms, max %.2f ms\n",
                  frames, framebuffer_->width(), framebuffer_->height(), labs::labName(state_.lab),
                  run.name, state_.showPanels ? "on" : "off",
                  render::Renderer::glRenderer().c_str(), at(0.5), at(0.5) / floorMedian, at(0.95),
                  ms.back());
    lines += line;
  }
  state_ = before;
  lab().setPlaying(state_, wasPlaying);
  wake();  // the state as it was, drawn again
  return lines;
}

}  // namespace gimbal::window
