// The platform lab: an inertial platform keeps its cluster fixed in space while the vehicle
// turns: three gimbals (Apollo's kind), which lock at a middle angle of 90°, against four
// (the Space Shuttle's), whose redundant inner roll a servoed outer roll holds at its null
// (docs/math.md §6). The time shown is part of the state: a frame at time t is the
// deterministic run from 0 to t, kept whole by the lab.
#pragma once

#include <memory>

#include "labs/lab.hpp"
#include "labs/platform/platform_run.hpp"
#include "labs/timed_lab.hpp"

namespace gimbal::labs::platform {

class PlatformLabView : public LabView {
 public:
  PlatformLabView(PlatformModel model, Readouts hidden)
      : model_(std::move(model)), hidden_(hidden) {}
  scene::Scene scene(const scene::Camera& camera) const override;
  void drawReadout(const ui::PanelStyle& style) const override;

  const PlatformModel& model() const { return model_; }
  static const PlatformModel& of(const LabView& view);

 private:
  PlatformModel model_;
  Readouts hidden_;
};

class PlatformLab : public TimedLab<PlatformState> {
 public:
  static constexpr const char* kName = "platform";
  const char* name() const override { return kName; }
  const char* title() const override { return "Inertial platforms"; }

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
  // Plays the run at wall-clock speed, from the time shown to its end.
  const char* playNoun(const AppState&) const override { return "run"; }
  const char* playDescription() const override { return "the run at wall-clock speed, to its end"; }

  std::vector<Readout> readouts() const override;
  const char* spokenSummary() const override {
    return "the vehicle turns at {vehicle_rate:.1f}°/s; the three-gimbal platform needs up to "
           "{largest_three_rate:.0f}°/s, the four-gimbal one {largest_four_rate:.0f}°/s";
  }
  std::vector<LessonActivity> lessonActivities() override;

  // The run of `state`, kept while only the time shown or the view changes.
  std::shared_ptr<const PlatformRun> runOf(const PlatformState& state) const {
    return run_.of(state);
  }

 private:
  LastRun<PlatformRun> run_;
};

}  // namespace gimbal::labs::platform
