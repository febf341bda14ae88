#include "web/browser_host.hpp"

#include <emscripten.h>

#include "labs/state_link.hpp"
#include "web/browser.hpp"
#include "window/window_app.hpp"

namespace gimbal::web {

std::string BrowserHost::shareState(const AppState& state, backends::WindowContext&) {
  shareLink(labs::stateFragment(state));
  return "copied a link to this scene";
}

bool BrowserHost::publishWidgetRects(const std::string& lines) {
  web::publishWidgetRects(lines);
  return true;
}

void BrowserHost::frameDrawn() { web::frameDrawn(); }

void BrowserHost::publishStatus(const std::string& message) { web::publishStatus(message); }

void BrowserHost::announce(const std::string& summary) { web::announce(summary); }

void BrowserHost::startFailed(const std::string& message) { pageMessage(message); }

int BrowserHost::run(window::WindowApp& app) {
  app.startClock();
  emscripten_set_main_loop_arg(
      [](void* arg) { static_cast<window::WindowApp*>(arg)->browserFrame(); }, &app, 0, true);
  return 0;
}

void BrowserHost::rest() {
  if (resting_) return;
  resting_ = true;
  emscripten_pause_main_loop();
}

void BrowserHost::resume() {
  if (!resting_) return;
  resting_ = false;
  emscripten_resume_main_loop();
}

}  // namespace gimbal::web
