#include "labs/gunner/gunner_lab.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/euler.hpp"
#include "core/mount.hpp"
#include "labs/camera_presets.hpp"
#include "labs/gunner/gunner_panel.hpp"
#include "labs/gunner/gunner_scene.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/sweep.hpp"
#include "state/json_fields.hpp"

namespace gimbal::labs::gunner {

namespace {

using namespace json_fields;

// Space's sweep: elevation 0° → 90°, held 1 s at the zenith, → 0°, held 1 s.
const std::vector<SweepKey> kElevationSweep = {{0, 0}, {3, 90}, {4, 90}, {7, 0}, {8, 0}};

class GunnerView : public LabView {
 public:
  GunnerView(const GunnerState& state, Readouts hidden, std::optional<AimFeedback> feedback,
             bool aimLit)
      : state_(state),
        mount_(mountOf(state)),
        hidden_(hidden),
        feedback_(feedback),
        aimLit_(aimLit) {}

  scene::Scene scene(const scene::Camera& camera) const override {
    return buildScene(state_, camera, feedback_, hidden_ & (kDofReadout | kRateFactor), aimLit_);
  }
  void drawReadout(const ui::PanelStyle& style) const override {
    gunner::drawReadout(state_, mount_, style, hidden_);
  }

 private:
  GunnerState state_;
  GunnerMount mount_;
  Readouts hidden_;
  std::optional<AimFeedback> feedback_;
  bool aimLit_;
};

}  // namespace

void GunnerLab::readSection(const nlohmann::json& g, AppState& state) const {
  GunnerState& s = state.section<GunnerState>();
  checkKeys(g, "\"gunner\"", {"azimuth", "elevation", "target"});
  readIfPresent(g, "azimuth", "gunner", s.azimuthDeg);
  readIfPresent(g, "elevation", "gunner", s.elevationDeg);
  if (g.contains("target")) {
    const Json& t = g["target"];
    checkKeys(t, "\"gunner.target\"", {"show", "azimuth", "elevation"});
    readIfPresent(t, "show", "gunner.target", s.target.show);
    readIfPresent(t, "azimuth", "gunner.target", s.target.azimuthDeg);
    readIfPresent(t, "elevation", "gunner.target", s.target.elevationDeg);
  }
}

nlohmann::ordered_json GunnerLab::writeSection(const AppState& state) const {
  const GunnerState& s = state.section<GunnerState>();
  return {{"azimuth", s.azimuthDeg},
          {"elevation", s.elevationDeg},
          {"target",
           {{"show", s.target.show},
            {"azimuth", s.target.azimuthDeg},
            {"elevation", s.target.elevationDeg}}}};
}

void GunnerLab::validate(const AppState& state) const {
  const GunnerState& s = state.section<GunnerState>();
  checkAngle(s.azimuthDeg, "gunner.azimuth");
  checkAngle(s.elevationDeg, "gunner.elevation");
  checkAngle(s.target.azimuthDeg, "gunner.target.azimuth");
  checkAngle(s.target.elevationDeg, "gunner.target.elevation");
  const auto inRange = [](double e) { return e >= -90.0 && e <= 90.0; };
  if (!inRange(s.elevationDeg) || !inRange(s.target.elevationDeg)) {
    throw StateError("elevation must be within [-90, 90] degrees");
  }
}

std::unique_ptr<LabView> GunnerLab::view(const AppState& state) const {
  std::optional<AimFeedback> feedback;
  if (exercise.set()) feedback = AimFeedback{exercise.errorDeg(), exercise.lost()};
  return std::make_unique<GunnerView>(state.section<GunnerState>(), concealed(), feedback,
                                      grabbed_ || hovered_);
}

void GunnerLab::drawControls(AppState& state, ui::Widgets& widgets) const {
  gunner::drawControls(state.section<GunnerState>(), widgets);
}

scene::Camera GunnerLab::autoCamera(const AppState& state, float aspect) const {
  return gunner::autoCamera(state.section<GunnerState>(), aspect);
}

std::vector<CameraPreset> GunnerLab::cameraPresets() const {
  return {{CameraView::Auto, "auto", false},
          {CameraView::CloseUp, "gunner's eye", true},
          {CameraView::Side, "side", false},
          {CameraView::Top, "top", false}};
}

scene::Camera GunnerLab::presetCamera(CameraView view, const AppState& state, float aspect) const {
  if (view != CameraView::CloseUp) {
    return autoSideTopCamera(view, autoCamera(state, aspect), kMountPosition, 30.0f);
  }
  // The gunner's eye: just above the barrel near the breech, along the core's line of
  // sight; "up" is the elevation direction ∂d/∂e, which stays defined at the zenith.
  const GunnerMount mount = mountOf(state.section<GunnerState>());
  const Eigen::Vector3f d = mount.lineOfSight().cast<float>();
  const Eigen::Vector3f up = mount.jacobian().col(1).normalized().cast<float>();
  scene::Camera c = autoCamera(state, aspect);
  c.eye = kMountPosition + 0.3f * d + 0.45f * up;
  c.target = kMountPosition + kSkyRadius * d;
  c.up = up;
  c.fovYDegrees = 50.0f;
  return c;
}

const std::vector<Parameter>& GunnerLab::parameters() const {
  static const std::vector<Parameter> list = {
      {"azimuth", "azimuth",
       [](AppState& s) -> double& { return s.section<GunnerState>().azimuthDeg; }},
      {"elevation", "elevation",
       [](AppState& s) -> double& { return s.section<GunnerState>().elevationDeg; }, -90.0, 90.0},
  };
  return list;
}

KeyRoles GunnerLab::keyRoles() const {
  KeyRoles roles;
  roles.horizontal = &parameters()[0];
  roles.vertical = &parameters()[1];
  roles.snaps = {0, 25, 80, 90};
  return roles;
}

void GunnerLab::toggleExercise(AppState& state) {
  if (exercise.ready()) {
    exercise.stop();
  } else {
    stop();  // the sweep and the slide would steer the gun or the target too
    exercise.setUp(state.section<GunnerState>());
  }
}

void GunnerLab::startSlide(AppState& state) {
  stop();
  sliding_ = true;
  slideSeconds_ = 0.0;
  state.section<GunnerState>().target.show = true;
  state.section<GunnerState>().target.azimuthDeg = state.section<GunnerState>().azimuthDeg;
  state.section<GunnerState>().target.elevationDeg = state.section<GunnerState>().elevationDeg;
}

void GunnerLab::setPlaying(AppState&, bool playing) {
  if (exercise.ready()) {
    if (playing) {
      exercise.play();
    } else {
      exercise.pause();
    }
    return;
  }
  sweep_.setPlaying(playing);
}

void GunnerLab::stop() {
  exercise.stop();
  sweep_.setPlaying(false);
  sliding_ = false;
}

std::vector<LabKey> GunnerLab::keys() {
  return {
      {'T', false, "T",
       "try-to-aim: set up a pass (Space starts it) / take it away; the arrows then slew at ¼ "
       "of the ring's limits while tapped, at the full limits once held 0.5 s",
       [this](AppState& s) { toggleExercise(s); }},
      {'A', false, "A", "try-to-aim: auto-gunner on / off",
       [this](AppState&) { autoGunner = !autoGunner; }},
  };
}

std::vector<AppState> GunnerLab::playFrames(const AppState& state, double fps) const {
  return sweepFrames(state, kElevationSweep, parameters()[1].field, fps);
}

bool GunnerLab::grab(const AppState& state, const Ray& ray) {
  if (exercise.running()) return false;
  const GunnerMount mount = mountOf(state.section<GunnerState>());
  const std::optional<double> radius = lineOfSightUnder(mount, ray);
  if (!radius) return false;
  stop();  // the sweep and the slide would move what the hand holds
  grabbed_ = Grip{SphereHold(*radius, ray, mount.lineOfSight()), mount.lineOfSight()};
  return true;
}

void GunnerLab::drag(AppState& state, const Ray& ray, bool snap) {
  if (!grabbed_) return;
  GunnerState& s = state.section<GunnerState>();
  const Eigen::Vector3d now = grabbed_->hold.move(ray);
  const Eigen::Vector3d sight = draggedLineOfSight(grabbed_->start, grabbed_->hold, now);
  const GunnerMount aim = aimAt(sight, deg2rad(s.azimuthDeg)).mount;
  // The turn of the ring the drag asks for, not another way round to the same azimuth: the
  // slider moves with the ring.
  s.azimuthDeg += rad2deg(wrapAngle(aim.azimuth - deg2rad(s.azimuthDeg)));
  s.elevationDeg = rad2deg(aim.elevation);
  if (snap) {
    s.azimuthDeg = 5.0 * std::round(s.azimuthDeg / 5.0);
    s.elevationDeg = 5.0 * std::round(s.elevationDeg / 5.0);
  }
}

bool GunnerLab::hover(const AppState& state, const std::optional<Ray>& ray) {
  const bool now = ray && !exercise.running() &&
                   lineOfSightUnder(mountOf(state.section<GunnerState>()), *ray).has_value();
  const bool changed = now != hovered_;
  hovered_ = now;
  return changed;
}

void GunnerLab::step(AppState& state, double dt, const StepInput& input) {
  GunnerState& s = state.section<GunnerState>();
  if (sweep_.playing()) s.elevationDeg = sweepValue(kElevationSweep, sweep_.advance(dt));
  if (sliding_) {
    slideSeconds_ += dt;
    const AimSolution target =
        aimAt(slide_.direction(deg2rad(s.azimuthDeg), deg2rad(s.elevationDeg), slideSeconds_),
              deg2rad(s.target.azimuthDeg));
    s.target.azimuthDeg = rad2deg(target.mount.azimuth);
    s.target.elevationDeg = rad2deg(target.mount.elevation);
  }
  if (!exercise.running()) return;
  for (int axis = 0; axis < 2; ++axis) {
    heldSeconds_[axis] = input.arrows[axis] != 0.0 ? heldSeconds_[axis] + dt : 0.0;
  }
  AimCommand command;
  const std::optional<Eigen::Vector3d> sky =
      input.drag ? std::optional(skyDirection(input.drag->origin, input.drag->direction,
                                              mountOf(s).lineOfSight(), kSkyRadius))
                 : std::nullopt;
  if (autoGunner) {
    command.pointAt = true;
    command.azimuthDeg = s.target.azimuthDeg;
    command.elevationDeg = s.target.elevationDeg;
  } else if (sky) {
    const AimSolution aim = aimAt(*sky, deg2rad(s.azimuthDeg));
    command.pointAt = true;
    command.azimuthDeg = rad2deg(aim.mount.azimuth);
    command.elevationDeg = rad2deg(aim.mount.elevation);
  } else {
    command.azimuthSign = input.arrows.x() * slewFraction(heldSeconds_.x());
    command.elevationSign = input.arrows.y() * slewFraction(heldSeconds_.y());
  }
  exercise.step(dt, command, s);
}

}  // namespace gimbal::labs::gunner
