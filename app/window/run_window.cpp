#include "window/run_window.hpp"

#include <cstdlib>

#include "window/desktop_host.hpp"
#include "window/window_app.hpp"

namespace gimbal::window {

namespace {

bool envSet(const char* name) {
  const char* value = std::getenv(name);
  return value && *value;
}

}  // namespace

bool displayAvailable() { return envSet("DISPLAY") || envSet("WAYLAND_DISPLAY"); }

int runWindow(const WindowOptions& options) {
  DesktopHost host;
  WindowApp app(options, host);
  return app.run();
}

}  // namespace gimbal::window
