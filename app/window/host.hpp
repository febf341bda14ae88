// Where the window app runs, and what differs there: the desktop (a GLFW window on a monitor,
// its own event loop, the clipboard, a rectangles file for the X tests: desktop_host.*) or a
// browser page (a canvas the page sizes, the page's animation frames, a link to share, what
// the page's tests read: web/browser_host.*). The app's shared code calls only this.
#pragma once

#include <string>

#include "backends/gl_context.hpp"
#include "state/state.hpp"
#include "window/layout.hpp"

namespace gimbal::window {

class WindowApp;

class Host {
 public:
  virtual ~Host() = default;

  // The remembered layout, made to fit before the window opens (the desktop's monitors).
  virtual void fitLayout(Layout& layout) = 0;
  // The window just opened at the layout's size (or the one asked for, `sizeAsked`): where it
  // goes and how it is paced. `firstRun`: no layout was remembered yet; `unpaced`: frames as
  // fast as they come (the CI modes measure them).
  virtual void placeWindow(backends::WindowContext& window, const Layout& layout, bool sizeAsked,
                           bool firstRun, bool unpaced) = 0;
  // Ctrl+L: hands the state on (the desktop: its JSON on the clipboard; the browser: a link
  // to it); returns what the status line says.
  virtual std::string shareState(const AppState& state, backends::WindowContext& window) = 0;
  // Whether the panels offer a "copy link" button (the browser's).
  virtual bool hasCopyLinkButton() const = 0;

  // For those who watch the app (the X tests, the page's tests): whether they read the
  // panels' widget rectangles, and the rectangles ("name x y width height" a line) when they
  // change; each frame drawn; each message.
  virtual bool publishesWidgetRects() const = 0;
  virtual bool publishWidgetRects(const std::string& lines) = 0;  // false: try again
  virtual void frameDrawn() = 0;
  virtual void publishStatus(const std::string& message) = 0;
  // For a screen reader: the scene's summary in words (labs::spokenSummary), each time it
  // changes and the scene has come to rest.
  virtual void announce(const std::string& summary) = 0;
  // The window or GL could not be set up (`message` is already on stderr).
  virtual void startFailed(const std::string& message) = 0;

  // Runs the app once it is set up, and returns its exit status: the desktop's event loop
  // (or a CI mode), or the browser's animation frames, which never return.
  virtual int run(WindowApp& app) = 0;
  // The browser's animation frames: none needed until the next event (the app is idle), and
  // needed again (an event woke it). The desktop's loop sleeps in glfwWaitEvents instead.
  virtual void rest() = 0;
  virtual void resume() = 0;
};

}  // namespace gimbal::window
