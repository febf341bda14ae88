// The loops the hosts run (host.hpp): the desktop's, which waits for events and draws until
// the window closes (or runs a CI mode, frame_modes.cpp), and the browser's frame at each
// display refresh. Both draw through tick().
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <iostream>

#include "window/window_app.hpp"

namespace gimbal::window {

void WindowApp::startClock() { lastTick_ = nextAnimationFrame_ = glfwGetTime(); }

int WindowApp::runDesktop() {
  if (options_.frames > 0) return runFramesMode();
  if (options_.benchFrames > 0) return runBenchMode();
  std::cout << "gimbal-lab window: F1 for help; "
            << (files_.statePath().empty()
                    ? std::string(kNoStateFile)
                    : "state file " + files_.statePath() +
                          (options_.newStateFile ? " (new: Ctrl+S creates it)" : ""))
            << std::endl;
  startClock();
  while (!window_->shouldClose()) {
    if (animating()) {
      // Animation frames at 60 Hz, woken early by input; no busy loop in between.
      glfwWaitEventsTimeout(std::max(0.0, nextAnimationFrame_ - glfwGetTime()));
    } else if (pendingFrames_ > 0) {
      window_->pollEvents();
    } else if (glfwGetTime() < toastUntil_) {
      glfwWaitEventsTimeout(toastUntil_ - glfwGetTime());  // then once more, without it
      wake();
    } else {
      glfwWaitEvents();  // idle: sleep until something happens
      wake();
    }
    tick();
  }
  saveLayoutOnExit();
  return 0;
}

void WindowApp::browserFrame() {
  // Events came in as callbacks since the last refresh; a notice that ran out needs a frame
  // to go.
  if (toastUntil_ > 0.0 && glfwGetTime() >= toastUntil_) {
    toastUntil_ = 0.0;
    wake();
  }
  if (animating() || pendingFrames_ > 0) tick();
  // Idle, with no notice to take down: no frames until an event wakes the app (wake()).
  if (idle() && toastUntil_ == 0.0) host_.rest();
}

void WindowApp::tick() {
  const double now = glfwGetTime();
  if (animating()) {
    if (now < nextAnimationFrame_ && pendingFrames_ == 0) return;
    stepAnimation(std::min(now - lastTick_, 0.1));
    nextAnimationFrame_ = now + kAnimationFrameSeconds;
  }
  lastTick_ = now;
  // F12 saves the still framebuffer, so its frame is drawn still even while things move.
  drawFrame(screenshotRequested_ ? std::optional(SceneQuality::Still) : std::nullopt);
  if (screenshotRequested_) {
    screenshotRequested_ = false;
    status(files_.saveScreenshot(framebuffer_->read()));
  }
  if (recording_) recordFrames();
  if (pendingFrames_ > 0) --pendingFrames_;
}

}  // namespace gimbal::window
