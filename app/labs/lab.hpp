// A lab: one topic of the course, with everything that is its own in app/labs/<name>/:
// its state section and JSON, its scene, its panel, its camera presets, its sweep, its
// time stepping, its readouts and its lessons' activities (its lesson steps are data:
// assets/lessons/). The rest of the app (the window, `snapshot`, the
// state file) reaches a lab only through this interface and the registry (registry.hpp).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "labs/readout.hpp"
#include "scene/scene.hpp"
#include "state/state.hpp"
#include "ui/widgets.hpp"

namespace gimbal::labs {

// A number of the lab's state, by name: what `snapshot --sweep NAME:...` sets and what the
// arrow keys nudge.
struct Parameter {
  const char* name;               // "elevation"
  const char* symbol;             // as the help writes it: "elevation", "α"
  double& (*field)(AppState& s);  // where it lives in the state
  // The range the state requires (the keys clamp to it); infinite for angles that wrap.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

// The camera views a lab can offer besides its automatic one (F5..F8 in the window).
enum class CameraView { Auto, CloseUp, Side, Top };

struct CameraPreset {
  CameraView view;
  const char* name;   // the button's label
  bool followsState;  // recomputed every frame (the gunner's eye follows the gun)
};

// A key of the lab's own: a letter or punctuation key, by its ASCII code (GLFW's key code
// for it), with or without Shift.
struct LabKey {
  int key;
  bool shift;
  const char* keys;  // as the help writes it: "S", "Shift+S"
  const char* description;
  std::function<void(AppState&)> apply;
  bool repeats = false;  // acts again while held, as the arrows do
};

// The window's generic keys, as this lab maps them.
struct KeyRoles {
  const Parameter* horizontal = nullptr;  // ← →
  const Parameter* vertical = nullptr;    // ↑ ↓, and the digit keys snap it
  const Parameter* third = nullptr;       // [ ]
  std::vector<double> snaps;              // the values of 0, 1, 2, ...: at most five
};

// Input for a lab's own time stepping while it captures the arrow keys and the mouse.
struct Ray {
  Eigen::Vector3f origin, direction;
};
struct StepInput {
  Eigen::Vector2d arrows = Eigen::Vector2d::Zero();  // held: x = → − ←, y = ↑ − ↓
  std::optional<Ray> drag;                           // the ray under a left-drag
};

// What a lab shows for one state: the lab derives its core model once, and the scene, the
// readout panel and the lesson answers all read that model.
class LabView {
 public:
  virtual ~LabView() = default;
  // The scene, seen through `camera` (usually Lab::cameraFor the state).
  virtual scene::Scene scene(const scene::Camera& camera) const = 0;
  // The readout: the sidebar's first section, every number from the core model.
  virtual void drawReadout(const ui::PanelStyle& style) const = 0;
};

// What a lesson step can ask of its lab beyond a state (a lesson file's `activity`): a set-up
// of the lab's own (a target that starts to slide, an exercise's pass) and live controls
// drawn with the question.
struct LessonActivity {
  std::string name;                         // "slide": as lesson files name it
  std::string description;                  // one line, for `gimbal-lab lessons readouts`
  std::function<void(AppState&)> setUp;     // after the step's state; may be empty
  std::function<bool(AppState&)> controls;  // returns whether they changed the state; may be empty
};

class Lab {
 public:
  virtual ~Lab() = default;

  // The state file's "scene" value and the key of the lab's section: "gunner".
  virtual const char* name() const = 0;
  virtual const char* title() const = 0;  // "Gunner's mount"

  // The state section: read on top of `state` (throws StateError), written whole, and
  // checked (throws StateError naming the bad value).
  virtual void readSection(const nlohmann::json& section, AppState& state) const = 0;
  virtual nlohmann::ordered_json writeSection(const AppState& state) const = 0;
  virtual void validate(const AppState& state) const = 0;

  virtual std::unique_ptr<LabView> view(const AppState& state) const = 0;
  // The lab's own part of the Controls section.
  virtual void drawControls(AppState& state, ui::Widgets& widgets) const = 0;

  // The lab's own view of `state`'s subject, framed for a viewport of `aspect` (width /
  // height).
  virtual scene::Camera autoCamera(const AppState& state, float aspect) const = 0;
  virtual std::vector<CameraPreset> cameraPresets() const = 0;
  // The camera of a preset view for `state`; Auto gives autoCamera().
  virtual scene::Camera presetCamera(CameraView view, const AppState& state,
                                     float aspect) const = 0;

  virtual const std::vector<Parameter>& parameters() const = 0;
  virtual KeyRoles keyRoles() const = 0;
  virtual std::vector<LabKey> keys() = 0;
  // Play/pause (Space): the lab's sweep of an angle, or its simulation's time, runs by
  // itself in step().
  virtual void setPlaying(AppState& state, bool playing) = 0;
  virtual bool playing() const = 0;
  // The button's "play sweep": "sweep", for what Space would play in `state`.
  virtual const char* playNoun(const AppState& state) const = 0;
  virtual const char* playDescription() const = 0;  // what the help says it plays

  // One cycle of what Space plays (the sweep there and back, the run from 0 to its end), as
  // the states of its frames at `fps` frames a second: what the window records as an
  // animated GIF (Ctrl+R). A lab that plays nothing gives the state alone.
  virtual std::vector<AppState> playFrames(const AppState& state, double /*fps*/) const {
    return {state};
  }

  // Whether step() has work: the play, or an exercise.
  virtual bool running() const { return playing(); }
  // While true, the arrow keys and left-drags go to step() instead of nudging and orbiting.
  virtual bool capturesInput() const { return false; }
  virtual void step(AppState& /*state*/, double /*dt*/, const StepInput& /*input*/) {}
  // Stops what runs (on reset, load and scene changes).
  virtual void stop() {}

  // Direct manipulation: whether a left press along `ray` takes hold of a part of the lab's
  // scene (a gimbal ring); then each move of the pointer turns it (`snap`, Shift: to round
  // values) until release(). Nothing by default, and then the drag orbits the camera.
  // hover() notes what the pointer is over (none: no ray), for the scene to light it, and
  // returns whether that changed.
  virtual bool grab(const AppState& /*state*/, const Ray& /*ray*/) { return false; }
  virtual void drag(AppState& /*state*/, const Ray& /*ray*/, bool /*snap*/) {}
  virtual void release() {}
  virtual bool hover(const AppState& /*state*/, const std::optional<Ray>& /*ray*/) { return false; }

  // Its public vocabulary: what its panel, scene and plots show, by name, for lesson files.
  virtual std::vector<Readout> readouts() const = 0;
  // What a screen reader says of a state (labs/spoken.hpp): clauses parted by "; " in the
  // lessons' placeholder language ("elevation {elevation:.1f}°; ..."), each said unless a
  // readout in it is concealed. Empty: nothing is said.
  virtual const char* spokenSummary() const { return ""; }
  virtual std::vector<LessonActivity> lessonActivities() { return {}; }

  // The camera a scene of `state` is seen through: the state's own, or the automatic one.
  scene::Camera cameraFor(const AppState& state, float aspect) const {
    return state.camera ? *state.camera : autoCamera(state, aspect);
  }

  // What its views hide from now on (the lessons set it; nothing by default, as in
  // snapshots).
  void conceal(Readouts readouts) { concealed_ = readouts; }
  Readouts concealed() const { return concealed_; }

 private:
  Readouts concealed_ = 0;
};

}  // namespace gimbal::labs
