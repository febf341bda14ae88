// One frame of Gimbal Lab, composed the same way for the window, the browser and `snapshot`,
// so that they give the same pixels: the sidebar's panels for the state (which may change it),
// then the lab's scene through its camera for the viewport beside the sidebar, in the theme,
// drawn by the renderer, its labels and the panels on top.
#pragma once

#include <functional>
#include <optional>

#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "render/framebuffer.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"
#include "state/state.hpp"

namespace gimbal::frame {

struct FrameSpec {
  int width = 1280, height = 720;  // the framebuffer's pixels
  // The panels' size unit; unset, the overlay's own once its frame has begun (ui::uiUnit()).
  std::optional<float> uiUnit;
  bool sidebarRight = false;
  float sheetShare = labs::kDefaultSheetShare;  // portrait: the panels' share of the height
  bool highContrast = false;
  // A fresh overlay (snapshot's) first runs the panels in settling frames (Overlay::settle).
  bool settle = false;
  // What went on ImGui's foreground list stays for Overlay::drawForeground (the window's
  // notices, which go on the screen only).
  bool holdForeground = false;
};

struct FrameHooks {
  // Draws the sidebar at `layout` for `view`, the view of `state`; returns whether it changed
  // the state (the window's, with its input, lessons and notices; snapshot's drawPanels).
  std::function<bool(const labs::FrameLayout& layout, AppState& state, const labs::LabView& view)>
      panels;
  // Once the panels ran: the framebuffer the frame goes into, and whether it shows the scene
  // (the window draws a moving scene single-sampled, and its benchmark's floor without one).
  // Unset: `target`, with the scene.
  struct Target {
    render::Framebuffer* framebuffer;
    bool scene = true;
  };
  std::function<Target()> target;
};

// Composes one frame of `state` (as the panels leave it) into `target`. Returns the layout.
labs::FrameLayout composeFrame(AppState& state, const labs::Labs& labs, const FrameSpec& spec,
                               const FrameHooks& hooks, render::Renderer& renderer,
                               render::Overlay& overlay, render::Framebuffer& target);

}  // namespace gimbal::frame
