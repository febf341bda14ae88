// A throwaway lab, kept in the test directory and added by the steps of
// docs/architecture.md ("Adding a lab") without a shared file edited: a bar turned by one
// angle. new_lab_test.cpp and labs_render_test.cpp register it after the built-in labs.
#pragma once

#include <memory>

#include "labs/lab.hpp"
#include "labs/registry.hpp"

namespace gimbal::labs::throwaway {

// Step 1: its state section.
struct ThrowawayState {
  double angleDeg = 10.0;  // within [−180°, 180°]
};

// Step 2: its lab.
class ThrowawayLab : public Lab {
 public:
  static constexpr const char* kName = "throwaway";
  const char* name() const override { return kName; }
  const char* title() const override { return "Throwaway lab"; }

  void readSection(const nlohmann::json& section, AppState& state) const override;
  nlohmann::ordered_json writeSection(const AppState& state) const override;
  void validate(const AppState& state) const override;

  std::unique_ptr<LabView> view(const AppState& state) const override;
  void drawControls(AppState& state, ui::Widgets& widgets) const override;

  scene::Camera autoCamera(const AppState& state, float aspect) const override;
  std::vector<CameraPreset> cameraPresets() const override { return {}; }
  scene::Camera presetCamera(CameraView, const AppState& state, float aspect) const override {
    return autoCamera(state, aspect);
  }

  const std::vector<Parameter>& parameters() const override;
  KeyRoles keyRoles() const override { return {}; }
  std::vector<LabKey> keys() override { return {}; }
  void setPlaying(AppState&, bool) override {}
  bool playing() const override { return false; }
  const char* playNoun(const AppState&) const override { return "nothing"; }
  const char* playDescription() const override { return "nothing: the bar stands still"; }

  std::vector<Readout> readouts() const override;
};

// The built-in labs and this one after them (step 3, done by the test: Labs' second
// constructor instead of a line in registry.cpp).
std::unique_ptr<Labs> labsWithThrowaway();

}  // namespace gimbal::labs::throwaway
