// The browser page's program: the window app on the page's canvas (web/browser.hpp), opening
// the scene its link asks for (labs/state_link.hpp), or the default scene with a message in
// the page when the link is bad; and the lesson file the link names, once fetched.
#include <emscripten.h>

#include <cstring>
#include <string>

#include "labs/state_file.hpp"
#include "labs/state_link.hpp"
#include "state/presets.hpp"
#include "text/printable.hpp"
#include "web/browser.hpp"
#include "web/browser_host.hpp"
#include "window/window_app.hpp"

namespace {

constexpr float kTouchFontScale = 1.5f;

// The app lives as long as the page: the browser calls its frames after main returns.
gimbal::window::WindowApp* app = nullptr;

}  // namespace

// The page passes a state file chosen in its file picker.
extern "C" EMSCRIPTEN_KEEPALIVE void gimbal_lab_load_state(const char* name, const char* text) {
  if (app) app->loadStateText(gimbal::printable(name), text);
}

// The page passes a lesson file: chosen in its file picker, or fetched for a #lessons= link.
extern "C" EMSCRIPTEN_KEEPALIVE void gimbal_lab_load_lessons(const char* name, const char* text) {
  if (app) app->loadLessonsText(gimbal::printable(name), text);
}

// The state as its JSON (a state file's text), for the page's tests; the caller frees it.
extern "C" EMSCRIPTEN_KEEPALIVE char* gimbal_lab_state_json() {
  return app ? strdup(gimbal::labs::stateToJson(app->state()).c_str()) : nullptr;
}

// 1 when the app has nothing to draw until the next event (WindowApp::idle), for the page's
// tests.
extern "C" EMSCRIPTEN_KEEPALIVE int gimbal_lab_idle() { return app && app->idle() ? 1 : 0; }

// The frame times of WindowApp::timeFrames, for the page's timing test; the caller frees it.
// Each frame ends once the browser's renderer has drawn it (Renderer::finish); the browser's
// compositing of the canvas into the page is not in them.
extern "C" EMSCRIPTEN_KEEPALIVE char* gimbal_lab_time_frames(int frames) {
  return app && frames > 0 ? strdup(app->timeFrames(frames).c_str()) : nullptr;
}

int main() {
  using namespace gimbal;
  window::WindowOptions options;
  const labs::FragmentParts link = labs::splitFragment(web::pageFragment());
  try {
    if (auto linked = labs::stateFromFragment(link.scene, options.state)) {
      options.state = *linked;
    }
  } catch (const std::exception& e) {  // StateError, PresetError
    web::pageMessage("This link's scene could not be opened (" + printable(e.what()) +
                     "); showing the default scene.");
  }
  // A finger needs about 9 mm: sliders and buttons half as large again as for a mouse.
  if (web::coarsePointer()) {
    options.fontScale = kTouchFontScale;
    options.touch = true;
  }
  static web::BrowserHost host;
  app = new window::WindowApp(options, host);
  if (!link.lessons.empty()) web::fetchLessons(link.lessons);
  return app->run();
}
