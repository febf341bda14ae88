// The gimbal lab: Euler angles in all 12 sequences, intrinsic and extrinsic, as three
// nested rings; the inverse problem and its singularity (docs/math.md §1) and the Euler
// parameters with the robust extraction (§3).
#pragma once

#include <memory>

#include "labs/gimbal/gimbal_model.hpp"
#include "labs/lab.hpp"
#include "labs/sweep.hpp"

// (The namespace is gimbal_lab: a nested `gimbal` would hide the project's own.)
namespace gimbal::labs::gimbal_lab {

class GimbalView : public LabView {
 public:
  // `hidden`: the readouts an open lesson question keeps back (gimbal_panel.hpp);
  // `highlighted`: the ring under the pointer or in the hand, -1 for none.
  GimbalView(const GimbalState& state, Readouts hidden, int highlighted = -1);
  scene::Scene scene(const scene::Camera& camera) const override;
  void drawReadout(const ui::PanelStyle& style) const override;

  const GimbalModel& model() const { return model_; }
  // The model of a view of this lab (the lessons' answers get their lab's own view).
  static const GimbalModel& of(const LabView& view);

 private:
  GimbalState state_;
  GimbalModel model_;
  Readouts hidden_;
  int highlighted_;
};

class GimbalLab : public Lab {
 public:
  static constexpr const char* kName = "gimbal";
  const char* name() const override { return kName; }
  const char* title() const override { return "Euler gimbal"; }

  void readSection(const nlohmann::json& section, AppState& state) const override;
  nlohmann::ordered_json writeSection(const AppState& state) const override;
  void validate(const AppState& state) const override;

  std::unique_ptr<LabView> view(const AppState& state) const override;
  void drawControls(AppState& state, ui::Widgets& widgets) const override;

  scene::Camera autoCamera(const AppState& state, float aspect) const override;
  std::vector<CameraPreset> cameraPresets() const override;
  scene::Camera presetCamera(CameraView view, const AppState& state, float aspect) const override;

  const std::vector<Parameter>& parameters() const override;
  KeyRoles keyRoles() const override;
  std::vector<LabKey> keys() override;
  // Space plays the sweep, or in the step-through (turns < 3) the three turns in order.
  void setPlaying(AppState& state, bool playing) override;
  bool playing() const override { return sweep_.playing(); }
  const char* playNoun(const AppState& state) const override;
  const char* playDescription() const override {
    return "the sweep, β through ±90° (0°/180° for proper Euler), pausing 1 s at each lock; in "
           "the step-through (T), the three turns one after another";
  }
  std::vector<AppState> playFrames(const AppState& state, double fps) const override;
  void step(AppState& state, double dt, const StepInput& input) override;
  void stop() override { sweep_.setPlaying(false); }

  // A ring taken by the pointer turns about its own axle, its angle following the pointer
  // round that axle; Shift snaps to 5°. Only the whole rotation's rings (not in the
  // step-through, whose rings stand at the turns made).
  bool grab(const AppState& state, const Ray& ray) override;
  void drag(AppState& state, const Ray& ray, bool snap) override;
  void release() override { grabbed_.reset(); }
  bool hover(const AppState& state, const std::optional<Ray>& ray) override;

  std::vector<Readout> readouts() const override;
  const char* spokenSummary() const override {
    return "{sequence} with angles {angles:.1f}°; {lock_distance:.1f}° from gimbal lock";
  }
  std::vector<LessonActivity> lessonActivities() override;

 private:
  SweepClock sweep_;
  bool playsTurns_ = false;  // what the play started with: the turns, or β
  // The lessons' "together" and "opposite" sliders: how far each has moved α and γ since
  // the step began.
  double togetherDeg_ = 0.0;
  double oppositeDeg_ = 0.0;
  // The ring in the hand: which, the height along its axle of the point taken (the plane
  // that point turns in), the direction to it then, and the ring's written angle then.
  struct Grip {
    int ring;
    double height;
    Eigen::Vector3d from;
    double angleDeg;
  };
  std::optional<Grip> grabbed_;
  int hovered_ = -1;
};

}  // namespace gimbal::labs::gimbal_lab
