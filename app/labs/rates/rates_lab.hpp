// The rates lab: a body turning at a constant body angular velocity, integrated three ways
// (the exact quaternion step, quaternion RK4, Euler-angle RK4); the Euler rates blow up as
// the path nears lock while the quaternion rates stay |ω|/2 (docs/math.md §4).
#pragma once

#include <memory>

#include "labs/lab.hpp"
#include "labs/rates/rates_run.hpp"
#include "labs/timed_lab.hpp"

namespace gimbal::labs::rates {

class RatesView : public LabView {
 public:
  // `hidden`: the readouts an open lesson question keeps back (rates_panel.hpp).
  RatesView(const RatesState& state, std::shared_ptr<const RatesRun> run, Readouts hidden = 0);
  scene::Scene scene(const scene::Camera& camera) const override;
  void drawReadout(const ui::PanelStyle& style) const override;

  const RateSample& sample() const { return sample_; }
  const RatesRun& run() const { return *run_; }
  // The view of this lab that a lesson answer gets.
  static const RatesView& of(const LabView& view);

 private:
  RatesState state_;
  std::shared_ptr<const RatesRun> run_;
  RateSample sample_;
  Readouts hidden_;
};

class RatesLab : public TimedLab<RatesState> {
 public:
  static constexpr const char* kName = "rates";
  const char* name() const override { return kName; }
  const char* title() const override { return "Rate kinematics"; }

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
  const char* playNoun(const AppState&) const override { return "motion"; }
  const char* playDescription() const override {
    return "the motion: the time runs at the chosen speed to the end of the run";
  }

  std::vector<Readout> readouts() const override;
  const char* spokenSummary() const override {
    return "t = {time:.2f} s; the reference is {lock_distance:.2f}° from the lock; the Euler-angle "
           "integration is off by {euler_error:.3g}°, the quaternion one by "
           "{quaternion_error:.3g}°";
  }

  // The run of `state`, from the cache when the settings are unchanged.
  std::shared_ptr<const RatesRun> runOf(const RatesState& state) const { return run_.of(state); }

 protected:
  // Play runs the time at the section's `speed` simulated seconds per second.
  double playSpeed(const AppState& state) const override {
    return state.section<RatesState>().speed;
  }

 private:
  LastRun<RatesRun> run_;
};

}  // namespace gimbal::labs::rates
