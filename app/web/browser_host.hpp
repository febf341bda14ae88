// The browser's host: the page sizes the canvas and runs the app at each display refresh;
// Ctrl+L puts a link in the address bar and on the clipboard; the page's tests read the
// frames, the widgets and the messages (browser.hpp).
#pragma once

#include <string>

#include "window/host.hpp"

namespace gimbal::web {

class BrowserHost : public window::Host {
 public:
  void fitLayout(window::Layout&) override {}  // the page decides the size
  void placeWindow(backends::WindowContext&, const window::Layout&, bool, bool, bool) override {}
  std::string shareState(const AppState& state, backends::WindowContext& window) override;
  bool hasCopyLinkButton() const override { return true; }

  bool publishesWidgetRects() const override { return true; }
  bool publishWidgetRects(const std::string& lines) override;
  void frameDrawn() override;
  void publishStatus(const std::string& message) override;
  void announce(const std::string& summary) override;
  void startFailed(const std::string& message) override;

  // Never returns: the browser calls the app's frames from then on.
  int run(window::WindowApp& app) override;
  // The page stops calling the app's frames while it is idle, so that an open page costs
  // nothing (on a phone, its battery) until a finger, a key or a file wakes it.
  void rest() override;
  void resume() override;

 private:
  bool resting_ = false;
};

}  // namespace gimbal::web
