// The mouse on the scene: left-drag orbits, right-drag pans, the wheel zooms; a left press
// on a part the lab lets one take (a gimbal ring) turns it instead while held, and the part
// under the pointer is lit; while a lab captures input (try-to-aim), a left-drag points,
// through the ray under the mouse.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <utility>

#include "labs/camera_presets.hpp"
#include "window/camera_control.hpp"
#include "window/window_app.hpp"

namespace gimbal::window {

void WindowApp::onMouseButton(int button, int action) {
  wake();
  showHint_ = false;
  if (action == GLFW_RELEASE) {
    if (button == dragButton_) dragButton_ = -1;
    if (grabbing_) {
      lab().release();
      releaseHeldCamera();
    }
    grabbing_ = false;
    return;
  }
  if (ImGui::GetIO().WantCaptureMouse) return;  // a panel has it
  if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
  dragButton_ = button;
  glfwGetCursorPos(window_->handle(), &lastX_, &lastY_);
  if (button == GLFW_MOUSE_BUTTON_LEFT && !lab().capturesInput()) {
    grabbing_ = lab().grab(state_, cursorRay());
    if (grabbing_) holdCameraForGrab();
  }
}

void WindowApp::holdCameraForGrab() {
  cameraBeforeGrab_ = CameraBeforeGrab{state_.camera, cameraView_};
  state_.camera = lab().cameraFor(state_, frame_.scene.aspect());
  cameraView_.reset();
}

void WindowApp::releaseHeldCamera() {
  if (!cameraBeforeGrab_) return;
  const CameraBeforeGrab before = *std::exchange(cameraBeforeGrab_, std::nullopt);
  // The camera the old setting gives now, after what the hand moved.
  const float aspect = frame_.scene.aspect();
  scene::Camera now = before.camera.value_or(lab().autoCamera(state_, aspect));
  if (before.view && labs::followsState(lab(), *before.view)) {
    now = lab().presetCamera(*before.view, state_, aspect);
  }
  const scene::Camera& held = *state_.camera;
  const float moved = (now.eye - held.eye).norm() + (now.target - held.target).norm() +
                      (now.up - held.up).norm() + std::abs(now.fovYDegrees - held.fovYDegrees);
  if (moved > 1e-4f * (held.eye - held.target).norm()) return;  // it stays where it is
  state_.camera = before.camera;
  cameraView_ = before.view;
}

std::optional<labs::Ray> WindowApp::dragRay() {
  if (dragButton_ != GLFW_MOUSE_BUTTON_LEFT || !lab().capturesInput()) return std::nullopt;
  return cursorRay();
}

labs::Ray WindowApp::cursorRay() {
  // The cursor in framebuffer pixels.
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window_->handle(), &ww, &wh);
  window_->framebufferSize(fw, fh);
  const float sx = static_cast<float>(fw) / static_cast<float>(std::max(ww, 1));
  const float sy = static_cast<float>(fh) / static_cast<float>(std::max(wh, 1));
  // ... then in the scene's viewport.
  const scene::Viewport& v = frame_.scene;
  const scene::Camera camera = lab().cameraFor(state_, v.aspect());
  return labs::Ray{
      camera.eye,
      pixelRay(camera, static_cast<float>(lastX_) * sx - static_cast<float>(v.x),
               static_cast<float>(lastY_) * sy - static_cast<float>(v.y), v.width, v.height)};
}

void WindowApp::onCursor(double x, double y) {
  wake();
  const float dx = static_cast<float>(x - lastX_), dy = static_cast<float>(y - lastY_);
  lastX_ = x;
  lastY_ = y;
  if (dragButton_ < 0) {
    // Over a panel the pointer is over no part of the scene.
    lab().hover(state_,
                ImGui::GetIO().WantCaptureMouse ? std::nullopt : std::optional(cursorRay()));
    return;
  }
  if (grabbing_) {
    GLFWwindow* w = window_->handle();
    const bool shift = glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    lab().drag(state_, cursorRay(), shift);
    return;
  }
  if (dragButton_ == GLFW_MOUSE_BUTTON_LEFT && lab().capturesInput()) return;  // dragRay()
  if (dragButton_ == GLFW_MOUSE_BUTTON_LEFT) {
    state_.camera = orbit(freeCamera(), dx, dy);
  } else {
    state_.camera = pan(freeCamera(), dx, dy, frame_.scene.height);
  }
}

void WindowApp::onScroll(double steps) {
  wake();
  showHint_ = false;
  if (ImGui::GetIO().WantCaptureMouse) return;
  state_.camera = zoom(freeCamera(), static_cast<float>(steps));
}

}  // namespace gimbal::window
