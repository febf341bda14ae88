// The interpolation lab: from attitude A to attitude B three ways, linear in the Euler angles,
// slerp and nlerp, side by side in time: the paths' trails, their |ω|, their lengths, and the
// short-way choice (docs/math.md §6). The time shown is part of the state; each frame computes
// the paths' attitudes at that time exactly.
#pragma once

#include <memory>

#include "labs/interpolate/interpolate_run.hpp"
#include "labs/lab.hpp"
#include "labs/timed_lab.hpp"

namespace gimbal::labs::interpolate {

class InterpolateView : public LabView {
 public:
  InterpolateView(InterpolateModel model, Readouts hidden)
      : model_(std::move(model)), hidden_(hidden) {}
  scene::Scene scene(const scene::Camera& camera) const override;
  void drawReadout(const ui::PanelStyle& style) const override;

  const InterpolateModel& model() const { return model_; }
  // The model of a view of this lab (the lessons' answers get their lab's own view).
  static const InterpolateModel& of(const LabView& view);

 private:
  InterpolateModel model_;
  Readouts hidden_;
};

class InterpolateLab : public TimedLab<InterpolateState> {
 public:
  static constexpr const char* kName = "interpolate";
  const char* name() const override { return kName; }
  const char* title() const override { return "Interpolation"; }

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
  // Plays the paths at wall-clock speed, from the time shown to B.
  const char* playNoun(const AppState&) const override { return "paths"; }
  const char* playDescription() const override {
    return "the paths from A to B at wall-clock speed";
  }

  std::vector<Readout> readouts() const override;
  const char* spokenSummary() const override {
    return "the shortest turn from A to B is {shortest_turn:.1f}°; the Euler-angle path turns "
           "{euler_length:.1f}°, slerp {slerp_length:.1f}° and nlerp {nlerp_length:.1f}°";
  }

  // The run of `state`, kept while only the time shown or what is shown changes.
  std::shared_ptr<const InterpolationRun> runOf(const InterpolateState& state) const {
    return run_.of(state);
  }

 private:
  LastRun<InterpolationRun> run_;
};

}  // namespace gimbal::labs::interpolate
