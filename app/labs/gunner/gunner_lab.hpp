// The gunner lab: the biplane gunner's azimuth/elevation ring mount, which loses a degree
// of freedom at 90° elevation (docs/math.md §2), with the try-to-aim exercise.
#pragma once

#include <memory>

#include "labs/gunner/aim_exercise.hpp"
#include "labs/gunner/gun_grab.hpp"
#include "labs/lab.hpp"
#include "labs/sweep.hpp"

namespace gimbal::labs::gunner {

class GunnerLab : public Lab {
 public:
  static constexpr const char* kName = "gunner";
  const char* name() const override { return kName; }
  const char* title() const override { return "Gunner's mount"; }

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
  void setPlaying(AppState& state, bool playing) override;
  // Space plays a try-to-aim pass once one is set up (T), else the sweep.
  bool playing() const override { return sweep_.playing() || exercise.running(); }
  const char* playNoun(const AppState&) const override {
    return exercise.ready() ? "pass" : "sweep";
  }
  const char* playDescription() const override {
    return "the sweep, elevation 0° → 90° → 0°; or the try-to-aim pass once one is set up (T)";
  }

  bool running() const override { return playing() || sliding_; }
  bool capturesInput() const override { return exercise.running(); }
  std::vector<AppState> playFrames(const AppState& state, double fps) const override;
  void step(AppState& state, double dt, const StepInput& input) override;
  void stop() override;

  // The aim point or the gun's barrel, taken by the pointer, turns the line of sight about
  // the pivot as the pointer moves; the mount follows (aimAt, the azimuth kept where the
  // aim passes the zenith) within its elevation range; Shift snaps both angles to 5°.
  // Not while a try-to-aim pass runs: its drags aim at the ring's rate limits.
  bool grab(const AppState& state, const Ray& ray) override;
  void drag(AppState& state, const Ray& ray, bool snap) override;
  void release() override { grabbed_.reset(); }
  bool hover(const AppState& state, const std::optional<Ray>& ray) override;

  std::vector<Readout> readouts() const override;
  const char* spokenSummary() const override {
    return "elevation {elevation:.1f}°, azimuth {azimuth:.1f}°; {effective_dof:.0f} effective "
           "degrees of freedom; a sideways aim needs the ring to turn {ring_rate_factor:.1f} times "
           "as fast";
  }
  std::vector<LessonActivity> lessonActivities() override;

  // Sets a pass up (it starts on Space), or takes it away while one is set up and not over.
  void toggleExercise(AppState& state);
  // The first lesson's target, sliding sideways across the line of sight (SideSlide).
  void startSlide(AppState& state);
  bool sliding() const { return sliding_; }

  AimExercise exercise;
  // The auto-gunner of the exercise: the gun steers toward the target by itself, as fast
  // as the limits allow, so a class can watch where even perfect aim fails.
  bool autoGunner = false;

 private:
  SweepClock sweep_;
  SideSlide slide_;
  bool sliding_ = false;
  double slideSeconds_ = 0.0;
  // How long each arrow (x: ← →, y: ↑ ↓) has been held, for slewFraction.
  Eigen::Vector2d heldSeconds_ = Eigen::Vector2d::Zero();
  // The line of sight in the hand: the point taken on it, and where it pointed then.
  struct Grip {
    SphereHold hold;
    Eigen::Vector3d start;
  };
  std::optional<Grip> grabbed_;
  bool hovered_ = false;
};

}  // namespace gimbal::labs::gunner
