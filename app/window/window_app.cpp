#include "window/window_app.hpp"

#include "render/gl.hpp"
// render/gl.hpp provides the GL declarations; GLFW must not include another GL header.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "files/atomic_file.hpp"
#include "frame/frame_composer.hpp"
#include "labs/camera_presets.hpp"
#include "labs/panels.hpp"
#include "labs/spoken.hpp"
#include "labs/state_file.hpp"
#include "text/printable.hpp"
#include "ui/theme.hpp"
#include "window/help.hpp"
#include "window/key_bindings.hpp"

namespace gimbal::window {

namespace {

constexpr float kBaseFontPixels = 20.0f;  // OverlayOptions' defaults, what snapshot uses
constexpr float kBaseBigFontPixels = 44.0f;

WindowApp* appOf(GLFWwindow* window) {
  return static_cast<WindowApp*>(glfwGetWindowUserPointer(window));
}

}  // namespace

WindowApp::WindowApp(const WindowOptions& options, Host& host)
    : options_(options),
      host_(host),
      state_(options.state),
      initial_(options.state),
      lastValid_(options.state),
      lessons_(labs_, options.lessons),
      files_(options.statePath, options.screenshotDir) {
  if (state_.camera) cameraView_.reset();
}

// ---- set-up ---------------------------------------------------------------------------

bool WindowApp::setUp(std::string& error) {
  const std::string configDir = configDirectory();
  if (!headlessMode() && !configDir.empty()) {
    layoutPath_ = (std::filesystem::path(configDir) / "layout.json").string();
    std::string warning;
    layout_ = loadLayout(layoutPath_, warning);
    if (!warning.empty()) std::cerr << "gimbal-lab: " << printable(warning) << '\n';
    host_.fitLayout(layout_);
  }
  const int width = options_.width.value_or(layout_.width);
  const int height = options_.height.value_or(layout_.height);
  fontScale_ =
      std::clamp(options_.fontScale.value_or(layout_.fontScale), kMinFontScale, kMaxFontScale);
  highContrast_ = layout_.highContrast;
  showLessons_ = layout_.lessonsOpen;
  sidebarRight_ = layout_.sidebarRight;

  window_ = backends::createWindow(width, height, kTitle, error);
  if (!window_) return false;
  GLFWwindow* handle = window_->handle();

  // Our callbacks go in before ImGui's backend, which then calls them from its own.
  glfwSetWindowUserPointer(handle, this);
  glfwSetKeyCallback(handle, [](GLFWwindow* w, int key, int, int action, int mods) {
    appOf(w)->onKey(key, action, mods);
  });
  glfwSetMouseButtonCallback(handle, [](GLFWwindow* w, int button, int action, int) {
    appOf(w)->onMouseButton(button, action);
  });
  glfwSetCursorPosCallback(handle,
                           [](GLFWwindow* w, double x, double y) { appOf(w)->onCursor(x, y); });
  glfwSetScrollCallback(handle, [](GLFWwindow* w, double, double dy) { appOf(w)->onScroll(dy); });
  glfwSetCharCallback(handle, [](GLFWwindow* w, unsigned) { appOf(w)->wake(); });
  glfwSetWindowRefreshCallback(handle, [](GLFWwindow* w) { appOf(w)->wake(); });
  glfwSetFramebufferSizeCallback(handle, [](GLFWwindow* w, int, int) { appOf(w)->wake(); });
  const bool sizeAsked = options_.width || options_.height;
  const bool firstRun = !layoutPath_.empty() && !std::filesystem::exists(layoutPath_);
  host_.placeWindow(*window_, layout_, sizeAsked, firstRun, headlessMode());

  renderer_ = render::Renderer::create(error);
  if (!renderer_) return false;
  framebuffer_ = std::make_unique<render::Framebuffer>();
  movingFramebuffer_ = std::make_unique<render::Framebuffer>(kMovingSamples);
  return makeOverlay(error);
}

// (Re)creates the ImGui overlay with fonts rasterised at the size they are shown: the font
// scale times the monitor's content scale, so text stays sharp on HiDPI screens. ImGui's
// coordinates are window coordinates, hence FontGlobalScale undoes the framebuffer scale.
bool WindowApp::makeOverlay(std::string& error) {
  GLFWwindow* handle = window_->handle();
  overlay_.reset();  // restores our GLFW callbacks before the new backend chains them
  const float contentScale = window_->contentScale();
  overlayContentScale_ = contentScale;
  int windowW = 1, windowH = 1, fbW = 1, fbH = 1;
  glfwGetWindowSize(handle, &windowW, &windowH);
  glfwGetFramebufferSize(handle, &fbW, &fbH);
  const float framebufferScale =
      windowW > 0 && fbW > 0 ? static_cast<float>(fbW) / static_cast<float>(windowW) : 1.0f;
  const float pixels = fontScale_ * std::max(contentScale, 0.5f);

  render::OverlayOptions overlayOptions;
  overlayOptions.window = handle;
  overlayOptions.fontPixels = kBaseFontPixels * pixels;
  overlayOptions.bigFontPixels = kBaseBigFontPixels * pixels;
  overlay_ = render::Overlay::create(overlayOptions, error);
  if (!overlay_) return false;
  ImGuiIO& io = ImGui::GetIO();
  io.FontGlobalScale = 1.0f / framebufferScale;
  ui::applyTheme(highContrast_, pixels / framebufferScale);
  return true;
}

// ---- frames ---------------------------------------------------------------------------

void WindowApp::drawFrame(std::optional<SceneQuality> forced) {
  // Moved to a screen of another scale (or the browser zoomed): fonts for the new one.
  if (window_->contentScale() != overlayContentScale_) rebuildOverlay_ = true;
  if (rebuildOverlay_) {
    rebuildOverlay_ = false;
    std::string error;
    if (!makeOverlay(error)) {
      std::cerr << "gimbal-lab: " << printable(error) << '\n';
      glfwSetWindowShouldClose(window_->handle(), GLFW_TRUE);
      return;
    }
  }
  keepValid();  // what the events since the last frame did
  int width = 0, height = 0;
  window_->framebufferSize(width, height);
  if (width <= 0 || height <= 0) return;  // minimised
  std::string error;
  if (!framebuffer_->resize(width, height, error) ||
      !movingFramebuffer_->resize(width, height, error)) {
    std::cerr << "gimbal-lab: " << printable(error) << '\n';
    glfwSetWindowShouldClose(window_->handle(), GLFW_TRUE);
    return;
  }

  replayTaps();
  frame::FrameSpec spec;
  spec.width = width;
  spec.height = height;
  spec.sidebarRight = sidebarRight_;
  spec.sheetShare = sheetShare_;
  spec.highContrast = highContrast_;
  // The notices (on the foreground list) go on the screen only, after the blit: the app's
  // framebuffer, which F12 saves, keeps the pixels `snapshot` gives for this state.
  spec.holdForeground = true;
  frame::FrameHooks hooks;
  hooks.panels = [this](const labs::FrameLayout& layout, AppState&, const labs::LabView& view) {
    frame_ = layout;
    return drawPanels(view);
  };
  SceneQuality quality = SceneQuality::Still;
  render::Framebuffer* target = framebuffer_.get();
  hooks.target = [&]() -> frame::FrameHooks::Target {
    quality = forced.value_or(sceneMoving() ? SceneQuality::Moving : SceneQuality::Still);
    // Single-sampled unless still; only a still frame is ever saved (F12) or compared.
    target = quality == SceneQuality::Still ? framebuffer_.get() : movingFramebuffer_.get();
    if (quality != SceneQuality::None && cameraView_ && labs::followsState(lab(), *cameraView_)) {
      state_.camera = lab().presetCamera(*cameraView_, state_, frame_.scene.aspect());
    }
    return {target, quality != SceneQuality::None};
  };
  frame::composeFrame(state_, labs_, spec, hooks, *renderer_, *overlay_, *framebuffer_);
  target->blitToScreen(width, height);
  overlay_->drawForeground();
  window_->swapBuffers();
  if (host_.publishesWidgetRects()) writeWidgetRects();
  if (!sceneMoving()) announceSummary();
  host_.frameDrawn();
  // Frames follow until the motion has stopped and a still frame has been drawn.
  if (quality == SceneQuality::Moving) wake();
}

// The sidebar, with the window's own parts: the lessons, the copy-link button, the help and
// the notices; the commands its buttons gave are performed. Whether the state changed.
bool WindowApp::drawPanels(const labs::LabView& view) {
  const ui::PanelStyle style{render::Overlay::bigFont(), highContrast_};
  labs::PanelOptions panelOptions;
  panelOptions.playing = lab().playing();
  panelOptions.highContrast = highContrast_;
  panelOptions.widgetRects = host_.publishesWidgetRects() ? &widgetRects_ : nullptr;
  panelOptions.copyLink = host_.hasCopyLinkButton();
  panelOptions.lessonsOpen = &showLessons_;
  panelOptions.lessons = [&](bool& open) { return lessons_.draw(state_, style, open); };
  panelOptions.recording = recordingProgress();
  panelOptions.recordingText = recordingText();
  ImGuiIO& io = ImGui::GetIO();  // set each frame: a rebuilt overlay starts without it
  if (panelsByKeyboard_) {
    io.ConfigFlags |= ImGuiConfigFlags_NavEnableKeyboard;
  } else {
    io.ConfigFlags &= ~ImGuiConfigFlags_NavEnableKeyboard;
  }
  if (focusPanels_) {
    ImGui::SetWindowFocus(panelsByKeyboard_ ? labs::kPanelsWindow : nullptr);
    focusPanels_ = false;
  }
  const labs::PanelResult result =
      labs::drawSidebar(frame_, state_, labs_, view, style.bigFont, panelOptions);
  for (ui::Command command : result.commands) perform(command);
  if (result.sheetDragPx) {
    // The handle follows the finger: the sheet grows as it is dragged up.
    if (!sheetShareAtPress_) sheetShareAtPress_ = sheetShare_;
    const float height = frame_.scene.height + frame_.sidebarSize.y + frame_.sheetHandle;
    sheetShare_ = std::clamp(*sheetShareAtPress_ - *result.sheetDragPx / height,
                             labs::kMinSheetShare, labs::kMaxSheetShare);
    wake();
  } else {
    sheetShareAtPress_.reset();
  }
  if (showHelp_) drawHelpOverlay(lab(), showHelp_);
  if (!headlessMode()) drawNotices();
  if (!result.changed && result.commands.empty()) return false;
  wake();
  keepValid();
  return true;
}

bool WindowApp::sceneMoving() {
  if (lab().running() || dragButton_ >= 0) return true;
  // A slider dragged (an entry being typed is active too, but does not move the scene).
  if (ImGui::IsAnyItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) return true;
  GLFWwindow* w = window_->handle();
  for (const int key : {GLFW_KEY_LEFT, GLFW_KEY_RIGHT, GLFW_KEY_UP, GLFW_KEY_DOWN,
                        GLFW_KEY_LEFT_BRACKET, GLFW_KEY_RIGHT_BRACKET}) {
    if (glfwGetKey(w, key) == GLFW_PRESS) return true;
  }
  return false;
}

// The message and the hint, centred in the scene on a dark box, over everything.
void WindowApp::drawNotices() {
  const bool toast = glfwGetTime() < toastUntil_;
  if (!toast && !showHint_) return;
  const scene::Viewport& v = frame_.scene;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  // Wrapped to the viewport's width; `y` is the top, or the bottom when `fromBottom`.
  const auto notice = [&](const std::string& text, float y, bool fromBottom) {
    const float pad = 8.0f * ui::uiUnit();
    const float wrap = static_cast<float>(v.width) - 4.0f * pad;
    const ImVec2 size = ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap);
    const ImVec2 at(static_cast<float>(v.x) + 0.5f * (static_cast<float>(v.width) - size.x),
                    fromBottom ? y - size.y : y);
    draw->AddRectFilled(ImVec2(at.x - pad, at.y - pad),
                        ImVec2(at.x + size.x + pad, at.y + size.y + pad), IM_COL32(0, 0, 0, 210),
                        4.0f);
    draw->AddText(ImGui::GetFont(), ImGui::GetFontSize(), at, IM_COL32(255, 255, 255, 255),
                  text.c_str(), nullptr, wrap);
  };
  const float line = ImGui::GetTextLineHeightWithSpacing();
  if (toast) notice(toast_, static_cast<float>(v.y) + line, false);
  if (showHint_) {
    notice(firstStartHint(options_.touch), static_cast<float>(v.y + v.height) - line, true);
  }
}

void WindowApp::keepValid() {
  try {
    labs::validateState(state_);
    lastValid_ = state_;
  } catch (const StateError& e) {
    state_ = lastValid_;
    status(std::string("kept the state: ") + e.what());
  }
}

void WindowApp::stepAnimation(double dt) {
  if (lab().running()) {
    labs::StepInput input;
    GLFWwindow* w = window_->handle();
    const auto held = [w](int key) { return glfwGetKey(w, key) == GLFW_PRESS ? 1.0 : 0.0; };
    input.arrows = {held(GLFW_KEY_RIGHT) - held(GLFW_KEY_LEFT),
                    held(GLFW_KEY_UP) - held(GLFW_KEY_DOWN)};
    input.drag = dragRay();
    lab().step(state_, dt, input);
  }
}

// ---- files ----------------------------------------------------------------------------

void WindowApp::saveLayoutOnExit() {
  if (layoutPath_.empty()) return;
  GLFWwindow* w = window_->handle();
  int x = windowedX_, y = windowedY_, width = windowedW_, height = windowedH_;
  if (!fullscreen_) {
    glfwGetWindowPos(w, &x, &y);
    glfwGetWindowSize(w, &width, &height);
  }
  layout_.x = x;
  layout_.y = y;
  layout_.width = width;
  layout_.height = height;
  layout_.fontScale = fontScale_;
  layout_.highContrast = highContrast_;
  layout_.lessonsOpen = showLessons_;
  layout_.sidebarRight = sidebarRight_;
  try {
    saveLayout(layoutPath_, layout_);
  } catch (const std::exception& e) {
    std::cerr << "gimbal-lab: could not save the layout: " << printable(e.what()) << '\n';
  }
}

void WindowApp::announceSummary() {
  std::string summary;
  try {
    summary = labs::spokenSummary(lab(), state_);
  } catch (const std::exception& e) {
    summary = std::string("(the summary cannot be said: ") + e.what() + ")";
  }
  if (summary == announced_) return;
  announced_ = summary;
  host_.announce(summary);
}

void WindowApp::writeWidgetRects() {
  std::ostringstream out;
  for (const auto& [name, r] : widgetRects_) {
    out << name << ' ' << r.x << ' ' << r.y << ' ' << r.z << ' ' << r.w << '\n';
  }
  if (out.str() != writtenRects_ && host_.publishWidgetRects(out.str())) writtenRects_ = out.str();
}

int WindowApp::run() {
  std::string error;
  if (!setUp(error)) {
    std::cerr << "gimbal-lab: cannot open the window: " << printable(error) << '\n';
    host_.startFailed("Gimbal Lab could not start: " + printable(error));
    return 1;
  }
  const int exitCode = host_.run(*this);  // the browser's never returns: the app lives on
  // GL objects go while the context is still current; the window last.
  overlay_.reset();
  framebuffer_.reset();
  movingFramebuffer_.reset();
  renderer_.reset();
  window_.reset();
  return exitCode;
}

}  // namespace gimbal::window
