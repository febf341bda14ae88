// The window application, on the desktop (runWindow) and in the browser (web_main.cpp): one
// class whose parts live in their own files: set-up and the frame (window_app.cpp), the loops its
// host runs (loops.cpp), commands and keys (commands.cpp), the mouse (input.cpp) and the CI
// modes (frame_modes.cpp). What differs between the desktop and the browser is its Host's
// (host.hpp). GL calls stay in render/ and platform/.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backends/gl_context.hpp"
#include "labs/lessons.hpp"
#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "render/framebuffer.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"
#include "ui/command.hpp"
#include "ui/widgets.hpp"
#include "window/host.hpp"
#include "window/layout.hpp"
#include "window/run_window.hpp"
#include "window/session_files.hpp"

namespace gimbal::window {

class WindowApp {
 public:
  // `host` outlives the app.
  WindowApp(const WindowOptions& options, Host& host);
  ~WindowApp();
  // Sets up the window and GL, then runs the host's loop; the exit status.
  int run();

  // The loops a host runs (loops.cpp): the desktop's, until the window closes, or a CI mode
  // (frame_modes.cpp); and the browser's, at each display refresh once startClock() has run.
  int runDesktop();
  void startClock();
  void browserFrame();

  // GLFW callbacks (input.cpp, commands.cpp).
  void onKey(int key, int action, int mods);
  void onMouseButton(int button, int action);
  void onCursor(double x, double y);
  void onScroll(double steps);
  void wake() {
    pendingFrames_ = kFramesAfterEvent;
    host_.resume();
  }
  // A state file's text, chosen in the browser's file picker (`name` is the file's).
  void loadStateText(const std::string& name, const std::string& text);
  // A lesson file's text (the browser's file picker or link): its steps are added after the
  // others and the first of them is set up, or the status says what is wrong.
  void loadLessonsText(const std::string& name, const std::string& text);
  const AppState& state() const { return state_; }
  // Times `frames` frames of each kind (frame_modes.cpp: the floor, unchanged, moving, still),
  // one line each, and puts the state back: `--bench-frames`, and the browser's timing test.
  std::string timeFrames(int frames);
  // Nothing left to draw until the next event: no lab running, no frame owed to the last
  // event. The browser's tests wait for this instead of for a quiet spell (web_main.cpp).
  bool idle() { return !animating() && pendingFrames_ == 0; }

 private:
  // After an event, ImGui needs a few frames to settle hover and layout; then the app waits.
  static constexpr int kFramesAfterEvent = 3;
  static constexpr const char* kTitle = "Gimbal Lab";
  static constexpr double kAnimationFrameSeconds = 1.0 / 60.0;
  static constexpr double kToastSeconds = 4.0;
  // While the scene moves (a sweep or a run playing, a slider or the camera dragged, an
  // angle key held) it is drawn single-sampled, at about a third of a still frame's cost on
  // llvmpipe; the first frame after the motion stops is drawn at full quality again, the
  // pixels `snapshot` gives.
  static constexpr int kMovingSamples = 0;

  bool headlessMode() const { return options_.frames > 0 || options_.benchFrames > 0; }
  labs::Lab& lab() { return labs_.of(state_.lab); }
  bool animating() { return lab().running(); }

  // window_app.cpp
  bool setUp(std::string& error);
  // Every state the window holds passes labs::validateState, so that Ctrl+S can always write it
  // and Ctrl+O or --state read it back the same: a change that leaves the limits (a typed
  // 1e999, an angle pushed past them key by key) is undone, and the status says why.
  void keepValid();
  bool makeOverlay(std::string& error);
  // What a frame draws: the scene at full quality or while it moves, or, for the
  // benchmark's floor, only the panels on a cleared single-sampled framebuffer (the least
  // any frame of this size costs).
  enum class SceneQuality { Still, Moving, None };
  // `forced`: that quality; otherwise Still or Moving as the input and the lab say.
  void drawFrame(std::optional<SceneQuality> forced = std::nullopt);
  bool drawPanels(const labs::LabView& view);
  bool sceneMoving();
  void stepAnimation(double dt);
  void saveLayoutOnExit();
  void writeWidgetRects();
  // Hands the scene's summary to the host when it changed (a screen reader says it).
  void announceSummary();
  std::string announced_;
  // One turn of the frame loop, once the events have come in: steps a running lab, draws,
  // saves a requested screenshot.
  void tick();

  // commands.cpp
  void perform(ui::Command command, bool shift = false);
  void nudge(const labs::Parameter* parameter, double degrees);
  void setCameraView(labs::CameraView view);
  scene::Camera& freeCamera();
  void changeFontScale(float scale);
  void toggleFullscreen();
  void loadState();
  // `loaded` (validated, as every loader does) replaces the state, and `message` says so.
  void adopt(const AppState& loaded, const std::string& message);
  void copyLink();
  void status(const std::string& message);
  void stopLabs();
  void sayWhoseKey(int key, bool shift);
  void noteTap(int key, int action);
  // Before a frame: keys tapped since the last one are down for this frame only.
  void replayTaps();

  // input.cpp
  std::optional<labs::Ray> dragRay();  // the cursor's ray while a capturing lab is dragged
  labs::Ray cursorRay();               // the ray under the cursor, into the scene

  // recording.cpp: one cycle of the play as an animated GIF.
  struct Recording;
  void toggleRecording();
  // Records the next frames, for about a tenth of a second; saves the GIF after the last.
  void recordFrames();
  std::optional<float> recordingProgress() const;
  std::string recordingText() const;

  // frame_modes.cpp
  int runFramesMode();
  int runBenchMode();

  WindowOptions options_;
  Host& host_;
  AppState state_;
  const AppState initial_;
  AppState lastValid_;  // the state as it was when keepValid() last passed it
  labs::Labs labs_;
  labs::Lessons lessons_;
  SessionFiles files_;
  std::string layoutPath_;
  Layout layout_;

  std::unique_ptr<backends::WindowContext> window_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::Overlay> overlay_;
  std::unique_ptr<render::Framebuffer> framebuffer_;        // still frames; F12 saves it
  std::unique_ptr<render::Framebuffer> movingFramebuffer_;  // kMovingSamples
  std::unique_ptr<Recording> recording_;                    // while one is made

  float fontScale_ = 1.0f;
  bool highContrast_ = false;
  // F2: ImGui's keyboard navigation has the keys, not the scene (focusPanels_: the sidebar
  // takes the focus, or gives it up, at the next frame).
  bool panelsByKeyboard_ = false;
  bool focusPanels_ = false;
  bool rebuildOverlay_ = false;
  bool showHelp_ = false;
  bool showLessons_ = false;
  bool fullscreen_ = false;
  int windowedX_ = 0, windowedY_ = 0, windowedW_ = 0, windowedH_ = 0;

  // The last message, shown in the scene until toastUntil_ (glfwGetTime seconds).
  std::string toast_;
  double toastUntil_ = 0.0;
  // Until the first key or click, a one-line hint at the foot of the scene.
  bool showHint_ = true;
  void drawNotices();

  // Where the panels and the scene went in the last frame.
  labs::FrameLayout frame_;
  bool sidebarRight_ = false;
  float sheetShare_ = labs::kDefaultSheetShare;  // portrait: the panels' sheet, dragged
  std::optional<float> sheetShareAtPress_;       // while its handle is held
  // The camera preset in use; none when the mouse has moved the camera freely.
  std::optional<labs::CameraView> cameraView_ = labs::CameraView::Auto;

  std::vector<int> pressedSinceFrame_, tapped_, heldForTap_;

  int dragButton_ = -1;
  bool grabbing_ = false;  // the left drag turns a part of the lab's (Lab::grab)
  // The camera as it was set before a grab: the view holds still while a part is in the
  // hand (the gunner's automatic camera would follow the gun the hand moves), and goes back
  // to this after it if that would not move the view.
  struct CameraBeforeGrab {
    std::optional<scene::Camera> camera;
    std::optional<labs::CameraView> view;
  };
  void holdCameraForGrab();
  void releaseHeldCamera();
  std::optional<CameraBeforeGrab> cameraBeforeGrab_;
  double lastX_ = 0.0, lastY_ = 0.0;
  int pendingFrames_ = kFramesAfterEvent;
  double lastTick_ = 0.0, nextAnimationFrame_ = 0.0;  // glfwGetTime seconds
  float overlayContentScale_ = 0.0f;  // the content scale the overlay's fonts were made for
  bool screenshotRequested_ = false;

  // The panels' widget rectangles, for tests that click controls (Host::publishWidgetRects).
  ui::WidgetRects widgetRects_;
  std::string writtenRects_;  // what was last published, to publish only on change
};

}  // namespace gimbal::window
