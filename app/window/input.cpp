// The mouse on the scene: left-drag orbits, right-drag pans, the wheel zooms; while a lab
// captures input (try-to-aim), a left-drag points instead, through the ray under the mouse.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

#include "window/camera_control.hpp"
#include "window/window_app.hpp"

namespace gimbal::window {

void WindowApp::onMouseButton(int button, int action) {
  wake();
  showHint_ = false;
  if (action == GLFW_RELEASE) {
    if (button == dragButton_) dragButton_ = -1;
    return;
  }
  if (ImGui::GetIO().WantCaptureMouse) return;  // a panel has it
  if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
  dragButton_ = button;
  glfwGetCursorPos(window_->handle(), &lastX_, &lastY_);
}

std::optional<labs::Ray> WindowApp::dragRay() {
  if (dragButton_ != GLFW_MOUSE_BUTTON_LEFT || !lab().capturesInput()) return std::nullopt;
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
  if (dragButton_ < 0) return;
  const float dx = static_cast<float>(x - lastX_), dy = static_cast<float>(y - lastY_);
  lastX_ = x;
  lastY_ = y;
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
