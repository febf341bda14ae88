// The desktop's host: a GLFW window on the monitors it finds, its own event loop.
#pragma once

#include <string>

#include "window/host.hpp"

namespace gimbal::window {

class DesktopHost : public Host {
 public:
  void fitLayout(Layout& layout) override;
  void placeWindow(backends::WindowContext& window, const Layout& layout, bool sizeAsked,
                   bool firstRun, bool unpaced) override;
  std::string shareState(const AppState& state, backends::WindowContext& window) override;
  bool hasCopyLinkButton() const override { return false; }

  // The X tests name a file in GIMBAL_LAB_WIDGET_RECTS to find the controls by.
  bool publishesWidgetRects() const override { return !widgetRectsPath_.empty(); }
  bool publishWidgetRects(const std::string& lines) override;
  void frameDrawn() override {}
  void publishStatus(const std::string&) override {}  // stdout has it
  // The desktop window has no bridge to a screen reader (GLFW and ImGui offer none).
  void announce(const std::string&) override {}
  void startFailed(const std::string&) override {}  // stderr has it

  int run(WindowApp& app) override;
  void rest() override {}  // the loop (runDesktop) waits for events itself
  void resume() override {}

 private:
  std::string widgetRectsPath_ = widgetRectsPathFromEnvironment();
  static std::string widgetRectsPathFromEnvironment();
};

}  // namespace gimbal::window
