// The attitude-control lab: quaternion PD control of a rigid spacecraft, its Lyapunov
// function, and unwinding (docs/math.md §5). The time shown is part of the state: a frame
// at time t is the deterministic run from 0 to t, kept whole by the lab so that scrubbing
// and playing do not simulate again.
#pragma once

#include <memory>

#include "labs/control/control_run.hpp"
#include "labs/lab.hpp"
#include "labs/timed_lab.hpp"

namespace gimbal::labs::control {

class ControlView : public LabView {
 public:
  // `hidden`: the readouts an open lesson question keeps back (control_panel.hpp).
  explicit ControlView(ControlModel model, Readouts hidden = 0)
      : model_(std::move(model)), hidden_(hidden) {}
  scene::Scene scene(const scene::Camera& camera) const override;
  void drawReadout(const ui::PanelStyle& style) const override;

  const ControlModel& model() const { return model_; }
  // The model of a view of this lab (the lessons' answers get their lab's own view).
  static const ControlModel& of(const LabView& view);

 private:
  ControlModel model_;
  Readouts hidden_;
};

class ControlLab : public TimedLab<ControlState> {
 public:
  static constexpr const char* kName = "control";
  const char* name() const override { return kName; }
  const char* title() const override { return "Attitude control"; }

  void readSection(const nlohmann::json& section, AppState& state) const override;
  nlohmann::ordered_json writeSection(const AppState& state) const override;
  void validate(const AppState& state) const override;

  std::unique_ptr<LabView> view(const AppState& state) const override;
  void drawControls(AppState& state, ui::Widgets& widgets) const override;

  scene::Camera autoCamera(const AppState& state, float aspect) const override;
  std::vector<CameraPreset> cameraPresets() const override;
  scene::Camera presetCamera(CameraView view, const AppState& state, float aspect) const override;

  const std::vector<Parameter>& parameters() const override;
  KeyRoles keyRoles() const override { return {}; }
  std::vector<LabKey> keys() override;
  // Plays the run at wall-clock speed, from the time shown to the end of the run.
  const char* playNoun(const AppState&) const override { return "run"; }
  const char* playDescription() const override { return "the run at wall-clock speed, to its end"; }

  std::vector<Readout> readouts() const override;
  const char* spokenSummary() const override {
    return "{law} law, k = {k:.2f}, K_d = {kd:.2f}; V falls from {v_start:.3g} to {v_end:.3g} in "
           "{duration:.0f} s; the body turns {turned_end:.1f}° in all";
  }
  std::vector<LessonActivity> lessonActivities() override;

  // The whole run of `state`'s settings under `law`, from the cache.
  std::shared_ptr<const ControlRun> run(const ControlState& state, ControlLaw law) const;

 private:
  // Views are const, and the runs they share are the lab's own.
  mutable RunCache cache_;
};

}  // namespace gimbal::labs::control
