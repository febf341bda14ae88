// The ImGui overlay: owns the ImGui context, the DejaVu Sans fonts and the OpenGL3 backend,
// and draws panels and scene labels into whatever framebuffer is bound (the same one as the
// scene, so snapshots include the panels). Needs a current GL context for its whole life.
//
// A frame:  beginFrame(w, h) → panel code and drawLabels(...) → endFrame() draws it.
// Headless, ImGui needs settling frames (docs/platform.md, Determinism: the first frame lacks the
// resize grip; measured here, the grip's pixels change once more on the second): settle() runs
// the panel code in them before the frame you capture.
#pragma once

#include <imgui.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/label_layout.hpp"
#include "scene/scene.hpp"

struct GLFWwindow;

namespace gimbal::render {

// Where DejaVu Sans is looked for, in order: beside an installed executable
// (PREFIX/bin/gimbal-lab → PREFIX/share/gimbal-lab/fonts/, so an installed copy moved
// elsewhere, a USB stick's among them, keeps its font), then Debian's fonts-dejavu-core.
std::vector<std::string> fontSearchPath();

struct OverlayOptions {
  std::string fontPath;         // empty: the first file of fontSearchPath() that exists
  float fontPixels = 20.0f;     // body text, readable on a projector at 1280×720
  float bigFontPixels = 44.0f;  // large readouts such as "Effective DOF"
  // The window whose input drives ImGui (via ImGui_ImplGlfw); null for headless, where
  // the display size comes from beginFrame and the time step is a fixed 1/60 s.
  GLFWwindow* window = nullptr;
};

class Overlay {
 public:
  // Null with `error` if the font file is missing or the GL backend fails.
  static std::unique_ptr<Overlay> create(const OverlayOptions& options, std::string& error);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Starts an ImGui frame for a width×height framebuffer (the window's own size in window
  // mode) and makes this overlay's ImGui context current for the panel code.
  void beginFrame(int width, int height);
  // Draws each label beside the pixel its world point projects to in `viewport` (the
  // scene's part of the framebuffer), where placeLabels() puts it, on its box
  // (scene/high_contrast.hpp; opaque in the high-contrast theme) and under the ImGui
  // windows, with a leader line to a label placed away from its point. Call between
  // beginFrame and endFrame. Returns where the labels went.
  std::vector<PlacedLabel> drawLabels(const scene::Scene& scene, const scene::Viewport& viewport,
                                      bool highContrast = false);
  // Ends the frame and draws it into the bound framebuffer. With `holdForeground`, what
  // went on ImGui's foreground draw list is left out, for drawForeground() to draw into
  // another framebuffer (the screen, for notices a screenshot must not show).
  void endFrame(bool holdForeground = false);
  void drawForeground();
  // Ends the frame without drawing (a settling frame).
  void discardFrame();
  // The settling frames a fresh overlay needs before a frame that is captured: each begun,
  // `panels` run, and discarded.
  void settle(int width, int height, const std::function<void()>& panels);

  // Makes this overlay's ImGui context the current one, as its frames do: after another
  // overlay's frame (a recording's), before the window's input reaches ImGui again.
  void makeCurrent() const { ImGui::SetCurrentContext(context_); }

  // The large font of the overlay whose frame is running; for panel code, e.g.
  // ImGui::PushFont(Overlay::bigFont()). Null outside an overlay frame.
  static ImFont* bigFont();

 private:
  Overlay() = default;

  ImGuiContext* context_ = nullptr;
  ImVector<ImWchar> glyphRanges_;  // must outlive the font atlas
  ImFont* bigFont_ = nullptr;
  bool glfwInput_ = false;
  bool rendererReady_ = false;
  ImDrawData foreground_;  // the held foreground list, valid until the next frame
};

}  // namespace gimbal::render
