#include "labs/gimbal/gimbal_lab.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/turns.hpp"
#include "labs/camera_presets.hpp"
#include "labs/gimbal/gimbal_grab.hpp"
#include "labs/gimbal/gimbal_panel.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/sweep.hpp"
#include "scene/euler_axis.hpp"
#include "scene/euler_gimbal.hpp"
#include "scene/turns_overlay.hpp"
#include "state/json_fields.hpp"
#include "text/number_text.hpp"
#include "text/printable.hpp"

namespace gimbal::labs::gimbal_lab {

namespace {

using namespace json_fields;

// The next (step +1) or previous (−1) of the 12 sequences, keeping intrinsic or extrinsic.
EulerSequence stepSequence(const EulerSequence& seq, int step) {
  const std::vector<std::string>& names = EulerSequence::allNames();
  const int half = static_cast<int>(names.size()) / 2;  // 12 intrinsic, then 12 extrinsic
  const std::string intrinsicName = EulerSequence{seq.axes, true}.name();
  const int i =
      static_cast<int>(std::find(names.begin(), names.end(), intrinsicName) - names.begin());
  EulerSequence next = *EulerSequence::parse(names[(i + step + half) % half]);
  next.intrinsic = seq.intrinsic;
  return next;
}

}  // namespace

void GimbalLab::readSection(const nlohmann::json& g, AppState& state) const {
  GimbalState& s = state.section<GimbalState>();
  checkKeys(g, "\"gimbal\"", {"sequence", "angles", "passive", "turns", "euler_axis"});
  if (g.contains("sequence")) s.sequence = readSequence(g["sequence"], "gimbal.sequence");
  if (g.contains("angles")) {
    Eigen::Vector3d a;
    readVector(g["angles"], "gimbal.angles", a);
    s.alphaDeg = a[0];
    s.betaDeg = a[1];
    s.gammaDeg = a[2];
  }
  readIfPresent(g, "passive", "gimbal", s.passive);
  readIfPresent(g, "turns", "gimbal.turns", s.turns);
  readIfPresent(g, "euler_axis", "gimbal", s.eulerAxis);
}

nlohmann::ordered_json GimbalLab::writeSection(const AppState& state) const {
  const GimbalState& s = state.section<GimbalState>();
  return {{"sequence", s.sequence.name()},
          {"angles", {s.alphaDeg, s.betaDeg, s.gammaDeg}},
          {"passive", s.passive},
          {"turns", s.turns},
          {"euler_axis", s.eulerAxis}};
}

void GimbalLab::validate(const AppState& state) const {
  const GimbalState& s = state.section<GimbalState>();
  for (double v : {s.alphaDeg, s.betaDeg, s.gammaDeg}) checkAngle(v, "gimbal.angles");
  if (!(s.turns >= 0.0 && s.turns <= kAllTurns)) {
    throw StateError("gimbal.turns must be within [0, 3] (the turns made), got " +
                     numberText(s.turns));
  }
}

GimbalView::GimbalView(const GimbalState& state, Readouts hidden, int highlighted)
    : state_(state), model_(modelOf(state)), hidden_(hidden), highlighted_(highlighted) {}

scene::Scene GimbalView::scene(const scene::Camera& camera) const {
  if (state_.turns >= kAllTurns) {
    scene::Scene scene =
        scene::eulerGimbalScene(model_, camera, !(hidden_ & kDetermined), highlighted_);
    if (state_.eulerAxis) scene::addEulerAxis(scene, model_.R);
    return scene;
  }
  // The step-through: the gimbal at the turns made (the later angles still 0), and over it
  // the frames and the turn in progress.
  const GimbalModel partial = GimbalModel::of(
      state_.sequence, anglesAfterTurns(anglesDeg(state_), state_.turns), state_.passive);
  // The partial rotation's own determined combination would contradict the panel's.
  scene::Scene scene = scene::eulerGimbalScene(partial, camera, false);
  scene::addTurnsOverlay(scene, SequenceTurns::of(state_.sequence, model_.angles), state_.turns,
                         model_.locked(), !(hidden_ & kTurnLock));
  return scene;
}

void GimbalView::drawReadout(const ui::PanelStyle& style) const {
  gimbal_lab::drawReadout(state_, model_, style, hidden_);
}

const GimbalModel& GimbalView::of(const LabView& view) {
  return dynamic_cast<const GimbalView&>(view).model();
}

std::unique_ptr<LabView> GimbalLab::view(const AppState& state) const {
  const int highlighted = grabbed_ ? grabbed_->ring : hovered_;
  return std::make_unique<GimbalView>(state.section<GimbalState>(), concealed(), highlighted);
}

namespace {

// The written angle (degrees) that turns ring `ring`: the rings nest in the intrinsic
// order, so an extrinsic sequence's outer ring turns by its third written angle.
double& ringAngle(GimbalState& s, const GimbalModel& model, int ring) {
  double* const written[3] = {&s.alphaDeg, &s.betaDeg, &s.gammaDeg};
  return *written[model.writtenIndex[static_cast<std::size_t>(ring)]];
}

}  // namespace

bool GimbalLab::grab(const AppState& state, const Ray& ray) {
  const GimbalState& s = state.section<GimbalState>();
  if (s.turns < kAllTurns) return false;
  const GimbalModel model = modelOf(s);
  const std::optional<RingHit> hit = ringUnder(model, ray);
  if (!hit) return false;
  // The point taken moves round the axle in the plane across it at its own height.
  const Eigen::Vector3d axle = model.axes.axes.col(hit->ring);
  const double height = (hit->point - scene::kGimbalCenter.cast<double>()).dot(axle);
  const std::optional<Eigen::Vector3d> from = turnPlaneDirection(axle, height, ray);
  if (!from) return false;
  grabbed_ = Grip{hit->ring, height, *from,
                  anglesDeg(s)[model.writtenIndex[static_cast<std::size_t>(hit->ring)]]};
  return true;
}

void GimbalLab::drag(AppState& state, const Ray& ray, bool snap) {
  if (!grabbed_) return;
  GimbalState& s = state.section<GimbalState>();
  // A ring's axle does not move when the ring itself turns: only the rings outside it move
  // it, and they are not in the hand.
  const GimbalModel model = modelOf(s);
  const Eigen::Vector3d axle = model.axes.axes.col(grabbed_->ring);
  const std::optional<Eigen::Vector3d> to = turnPlaneDirection(axle, grabbed_->height, ray);
  if (!to) return;  // the pointer off the plane's visible side: keep the angle
  double angle =
      rad2deg(wrapAngle(deg2rad(grabbed_->angleDeg) + angleAbout(axle, grabbed_->from, *to)));
  if (snap) angle = 5.0 * std::round(angle / 5.0);
  ringAngle(s, model, grabbed_->ring) = angle;
}

bool GimbalLab::hover(const AppState& state, const std::optional<Ray>& ray) {
  const GimbalState& s = state.section<GimbalState>();
  std::optional<RingHit> hit;
  if (ray && s.turns >= kAllTurns) hit = ringUnder(modelOf(s), *ray);
  const int now = hit ? hit->ring : -1;
  const bool changed = now != hovered_;
  hovered_ = now;
  return changed;
}

void GimbalLab::drawControls(AppState& state, ui::Widgets& widgets) const {
  gimbal_lab::drawControls(state.section<GimbalState>(), widgets);
}

scene::Camera GimbalLab::autoCamera(const AppState&, float aspect) const {
  return scene::eulerGimbalCamera(aspect);
}

std::vector<CameraPreset> GimbalLab::cameraPresets() const { return autoSideTopPresets(); }

scene::Camera GimbalLab::presetCamera(CameraView view, const AppState& state, float aspect) const {
  return autoSideTopCamera(view, autoCamera(state, aspect), scene::kGimbalCenter, 15.0f);
}

const std::vector<Parameter>& GimbalLab::parameters() const {
  static const std::vector<Parameter> list = {
      {"alpha", "α", [](AppState& s) -> double& { return s.section<GimbalState>().alphaDeg; }},
      {"beta", "β", [](AppState& s) -> double& { return s.section<GimbalState>().betaDeg; }},
      {"gamma", "γ", [](AppState& s) -> double& { return s.section<GimbalState>().gammaDeg; }},
      {"turns", "turns", [](AppState& s) -> double& { return s.section<GimbalState>().turns; }, 0.0,
       kAllTurns},
  };
  return list;
}

KeyRoles GimbalLab::keyRoles() const {
  KeyRoles roles;
  roles.horizontal = &parameters()[0];
  roles.vertical = &parameters()[1];
  roles.third = &parameters()[2];
  roles.snaps = {0, 25, 80, 90, -90};
  return roles;
}

std::vector<LabKey> GimbalLab::keys() {
  const auto together = [](double degrees) {
    return [degrees](AppState& s) {
      s.section<GimbalState>().alphaDeg += degrees;
      s.section<GimbalState>().gammaDeg += degrees;
    };
  };
  return {
      {'S', false, "S", "next Euler sequence",
       [](AppState& s) {
         s.section<GimbalState>().sequence = stepSequence(s.section<GimbalState>().sequence, 1);
       }},
      {'S', true, "Shift+S", "previous Euler sequence",
       [](AppState& s) {
         s.section<GimbalState>().sequence = stepSequence(s.section<GimbalState>().sequence, -1);
       }},
      {'I', false, "I", "intrinsic / extrinsic, the same rotation: ZYX (α, β, γ) is xyz (γ, β, α)",
       [](AppState& s) {
         switchKind(s.section<GimbalState>().sequence, s.section<GimbalState>().alphaDeg,
                    s.section<GimbalState>().gammaDeg);
       }},
      {'E', false, "E", "Euler's axis: the rotation as one turn about one axis, shown / hidden",
       [](AppState& s) {
         s.section<GimbalState>().eulerAxis = !s.section<GimbalState>().eulerAxis;
       }},
      {'P', false, "P", "active R / passive C = Rᵀ",
       [](AppState& s) { s.section<GimbalState>().passive = !s.section<GimbalState>().passive; }},
      {'T', false, "T", "the step-through: one turn more (after all three, none)",
       [](AppState& s) {
         double& turns = s.section<GimbalState>().turns;
         turns = turns >= kAllTurns ? 0.0 : std::floor(turns) + 1.0;
       }},
      {'T', true, "Shift+T", "the step-through: one turn back",
       [](AppState& s) {
         double& turns = s.section<GimbalState>().turns;
         turns = std::max(0.0, std::ceil(turns) - 1.0);
       }},
      {',', false, ",", "α and γ together, −5°: at β = 90° the body does not move", together(-5.0),
       true},
      {'.', false, ".", "α and γ together, +5°", together(5.0), true},
  };
}

namespace {

// Space's sweep of β through both locks, held 1 s at each: ±90° for Tait–Bryan, 0°/180° for
// proper Euler.
const std::vector<SweepKey>& betaSweep(const AppState& state) {
  static const std::vector<SweepKey> taitBryan = {{0, 0},    {3, 90},   {4, 90}, {7, 0},
                                                  {10, -90}, {11, -90}, {14, 0}};
  static const std::vector<SweepKey> proper = {{0, 90}, {3, 180}, {4, 180}, {7, 90},
                                               {10, 0}, {11, 0},  {14, 90}};
  return state.section<GimbalState>().sequence.isProperEuler() ? proper : taitBryan;
}

// The step-through's play: each turn made in a second, held 0.6 s before the next, and the
// whole rotation held 1.2 s before it starts again from none.
const std::vector<SweepKey> kTurnsPlay = {{0, 0},   {0.6, 0}, {1.6, 1}, {2.2, 1},
                                          {3.2, 2}, {3.8, 2}, {4.8, 3}, {6.0, 3}};

bool steppingThrough(const AppState& state) {
  return state.section<GimbalState>().turns < kAllTurns;
}

}  // namespace

const char* GimbalLab::playNoun(const AppState& state) const {
  const bool turns = sweep_.playing() ? playsTurns_ : steppingThrough(state);
  return turns ? "turns" : "sweep";
}

void GimbalLab::setPlaying(AppState& state, bool playing) {
  playsTurns_ = steppingThrough(state);
  sweep_.setPlaying(playing);
}

std::vector<AppState> GimbalLab::playFrames(const AppState& state, double fps) const {
  if (steppingThrough(state)) return sweepFrames(state, kTurnsPlay, parameters()[3].field, fps);
  return sweepFrames(state, betaSweep(state), parameters()[1].field, fps);
}

void GimbalLab::step(AppState& state, double dt, const StepInput&) {
  if (!sweep_.playing()) return;
  GimbalState& s = state.section<GimbalState>();
  const double seconds = sweep_.advance(dt);
  if (playsTurns_) {
    s.turns = sweepValue(kTurnsPlay, seconds);
  } else {
    s.betaDeg = sweepValue(betaSweep(state), seconds);
  }
}

}  // namespace gimbal::labs::gimbal_lab
