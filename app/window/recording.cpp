// The window's recording (Ctrl+R, the Controls' "record GIF"): one cycle of what Space
// plays (Lab::playFrames), drawn frame by frame beside the window's own frames through the
// same frame composer as `snapshot`, into a framebuffer and an ImGui overlay of its own, and
// saved as an animated GIF beside the screenshots (in the browser: downloaded).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

#include "frame/frame_composer.hpp"
#include "render/gif.hpp"
#include "ui/theme.hpp"
#include "window/window_app.hpp"

namespace gimbal::window {

namespace {

constexpr int kRecordFps = 25;
// A longer run is recorded at fewer frames a second, so that a cycle is at most this many.
constexpr std::size_t kMaxRecordFrames = 300;
// The frames wait in memory for the palette: at most this many pixels in all (as snapshot's).
constexpr double kMaxRecordPixels = 150e6;
// Each tick records frames for about this long, so the window keeps answering.
constexpr double kRecordSecondsPerTick = 0.1;

}  // namespace

struct WindowApp::Recording {
  std::vector<AppState> frames;
  std::size_t next = 0;
  int width = 0, height = 0, fps = kRecordFps;
  float unit = 1.0f;  // the panels' size unit at the recording's size
  std::unique_ptr<render::Overlay> overlay;
  render::Framebuffer framebuffer;
  render::GifEncoder encoder;
};

WindowApp::~WindowApp() = default;

std::optional<float> WindowApp::recordingProgress() const {
  if (!recording_) return std::nullopt;
  return static_cast<float>(recording_->next) / static_cast<float>(recording_->frames.size());
}

std::string WindowApp::recordingText() const {
  if (!recording_) return "";
  return "recording frame " + std::to_string(recording_->next + 1) + " of " +
         std::to_string(recording_->frames.size());
}

void WindowApp::toggleRecording() {
  if (recording_) {
    recording_.reset();
    overlay_->makeCurrent();
    status("recording cancelled");
    return;
  }
  keepValid();
  int fps = kRecordFps;
  std::vector<AppState> frames = lab().playFrames(state_, fps);
  if (frames.size() > kMaxRecordFrames) {
    fps = std::max(1, static_cast<int>(kRecordFps * kMaxRecordFrames / frames.size()));
    frames = lab().playFrames(state_, fps);
  }
  if (frames.size() < 2) {
    status(std::string("nothing to record: the ") + lab().title() + " plays nothing");
    return;
  }
  auto r = std::make_unique<Recording>();
  r->fps = fps;
  window_->framebufferSize(r->width, r->height);
  // Smaller than the window when the frames would not fit in memory, with the panels made
  // smaller alike, so the recording looks as the window does.
  const double scale = std::min(
      1.0,
      std::sqrt(kMaxRecordPixels / (static_cast<double>(frames.size()) * r->width * r->height)));
  r->width = std::max(16, static_cast<int>(r->width * scale));
  r->height = std::max(16, static_cast<int>(r->height * scale));
  r->unit = static_cast<float>(fontScale_ * std::max(window_->contentScale(), 0.5f) * scale);
  render::OverlayOptions options;  // headless: no window's input
  options.fontPixels *= r->unit;
  options.bigFontPixels *= r->unit;
  std::string error;
  r->overlay = render::Overlay::create(options, error);
  if (r->overlay) ui::applyTheme(highContrast_, r->unit);
  overlay_->makeCurrent();
  if (!r->overlay || !r->framebuffer.resize(r->width, r->height, error)) {
    status("could not record: " + error);
    return;
  }
  r->frames = std::move(frames);
  status("recording " + std::to_string(r->frames.size()) + " frames at " +
         std::to_string(r->width) + "x" + std::to_string(r->height) + ", " + std::to_string(fps) +
         " a second");
  recording_ = std::move(r);
  wake();
}

void WindowApp::recordFrames() {
  Recording& r = *recording_;
  const double start = glfwGetTime();
  try {
    do {
      AppState shown = r.frames[r.next];
      frame::FrameSpec spec;
      spec.width = r.width;
      spec.height = r.height;
      spec.uiUnit = r.unit;
      spec.sidebarRight = sidebarRight_;
      spec.highContrast = highContrast_;
      spec.settle = true;
      frame::FrameHooks hooks;
      hooks.panels = [this](const labs::FrameLayout& layout, AppState& s,
                            const labs::LabView& view) {
        if (s.showPanels) labs::drawPanels(layout, s, view, render::Overlay::bigFont(), labs_);
        return false;
      };
      frame::composeFrame(shown, labs_, spec, hooks, *renderer_, *r.overlay, r.framebuffer);
      r.encoder.add(r.framebuffer.read());
      ++r.next;
    } while (r.next < r.frames.size() && glfwGetTime() - start < kRecordSecondsPerTick);
    overlay_->makeCurrent();
    if (r.next == r.frames.size()) {
      const std::string gif = r.encoder.encode({r.fps, true});
      recording_.reset();
      overlay_->makeCurrent();
      status(files_.saveAnimation(gif));
    }
  } catch (const render::GifError& e) {
    recording_.reset();
    overlay_->makeCurrent();
    status(std::string("could not record: ") + e.what());
  }
  wake();
}

}  // namespace gimbal::window
