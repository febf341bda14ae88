#include "window/desktop_host.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>

#include "files/atomic_file.hpp"
#include "labs/state_file.hpp"
#include "text/printable.hpp"
#include "window/window_app.hpp"

namespace gimbal::window {

std::string DesktopHost::widgetRectsPathFromEnvironment() {
  const char* path = std::getenv("GIMBAL_LAB_WIDGET_RECTS");
  return path ? path : "";
}

// A remembered size from a larger monitor is cut to the primary monitor's work area, and a
// remembered position off every monitor is dropped (the window manager places the window).
void DesktopHost::fitLayout(Layout& layout) {
  if (!glfwInit()) return;  // createWindow then says why
  GLFWmonitor* primary = glfwGetPrimaryMonitor();
  if (!primary) return;
  int x = 0, y = 0, width = 0, height = 0;
  glfwGetMonitorWorkarea(primary, &x, &y, &width, &height);
  if (width >= kMinLayoutSize) layout.width = std::min(layout.width, width);
  if (height >= kMinLayoutSize) layout.height = std::min(layout.height, height);
  if (!layout.x || !layout.y) return;
  int count = 0;
  GLFWmonitor** monitors = glfwGetMonitors(&count);
  for (int i = 0; i < count; ++i) {
    glfwGetMonitorWorkarea(monitors[i], &x, &y, &width, &height);
    if (*layout.x >= x && *layout.x < x + width && *layout.y >= y && *layout.y < y + height) return;
  }
  layout.x.reset();
  layout.y.reset();
}

void DesktopHost::placeWindow(backends::WindowContext& window, const Layout& layout, bool sizeAsked,
                              bool firstRun, bool unpaced) {
  GLFWwindow* handle = window.handle();
  if (layout.x && layout.y && !sizeAsked) glfwSetWindowPos(handle, *layout.x, *layout.y);
  // HiDPI where window coordinates are pixels (X11): the default size is meant at 96 dpi,
  // so grow it by the content scale. (Where the framebuffer is already scaled, as on
  // Wayland or macOS, the window manager does this itself.)
  const float contentScale = window.contentScale();
  int fbW = 0, fbH = 0;
  glfwGetFramebufferSize(handle, &fbW, &fbH);
  if (contentScale > 1.0f && fbW == layout.width && fbH == layout.height && firstRun &&
      !sizeAsked) {
    glfwSetWindowSize(handle, static_cast<int>(layout.width * contentScale),
                      static_cast<int>(layout.height * contentScale));
  }
  // Measuring frame times needs frames as fast as they come; elsewhere sync to the display.
  glfwSwapInterval(unpaced ? 0 : 1);
  // A new content scale (GLFW 3.3's callback) needs a frame: drawFrame then rebuilds the
  // fonts for it.
  glfwSetWindowContentScaleCallback(handle, [](GLFWwindow* w, float, float) {
    static_cast<WindowApp*>(glfwGetWindowUserPointer(w))->wake();
  });
}

std::string DesktopHost::shareState(const AppState& state, backends::WindowContext& window) {
  glfwSetClipboardString(window.handle(), labs::stateToJson(state).c_str());
  return "copied the state (its JSON) to the clipboard";
}

bool DesktopHost::publishWidgetRects(const std::string& lines) {
  try {
    writeFileAtomically(widgetRectsPath_, lines);
    return true;
  } catch (const FileError& e) {
    std::cerr << "gimbal-lab: " << printable(e.what()) << '\n';
    return false;
  }
}

int DesktopHost::run(WindowApp& app) { return app.runDesktop(); }

}  // namespace gimbal::window
