#include "labs/rates/rates_lab.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "labs/camera_presets.hpp"
#include "labs/rates/rates_panel.hpp"
#include "labs/rates/rates_scene.hpp"
#include "labs/rates/rates_state.hpp"
#include "scene/euler_gimbal.hpp"
#include "state/json_fields.hpp"
#include "text/number_text.hpp"

namespace gimbal::labs::rates {

namespace {

using namespace json_fields;

// The ranges the state must be in. ω up to a turn per second; h from 1 to 100 ms; runs
// up to two minutes and 120,000 steps, which take about a tenth of a second to simulate.
constexpr double kMaxRateDegPerS = 360.0;
constexpr double kMinStep = 0.001, kMaxStep = 0.1;
constexpr double kMaxDuration = 120.0;
constexpr double kMaxSteps = 120000.0;
constexpr double kMinSpeed = 0.1, kMaxSpeed = 10.0;
// The ',' and '.' keys step the time shown by this much: a tenth of the second that the
// pass near lock takes.
constexpr double kTimeKeyStep = 0.1;

}  // namespace

RatesView::RatesView(const RatesState& state, std::shared_ptr<const RatesRun> run, Readouts hidden)
    : state_(state), run_(std::move(run)), sample_(run_->sampleAt(state.time)), hidden_(hidden) {}

scene::Scene RatesView::scene(const scene::Camera& camera) const {
  return buildScene(state_, sample_, *run_, camera, hidden_ & kErrors);
}

void RatesView::drawReadout(const ui::PanelStyle& style) const {
  rates::drawReadout(state_, sample_, *run_, style, hidden_);
}

const RatesView& RatesView::of(const LabView& view) { return dynamic_cast<const RatesView&>(view); }

void RatesLab::readSection(const nlohmann::json& r, AppState& state) const {
  RatesState& s = state.section<RatesState>();
  checkKeys(r, "\"rates\"", {"omega", "sequence", "start", "step", "duration", "time", "speed"});
  if (r.contains("omega")) readVector(r["omega"], "rates.omega", s.omegaDegPerS);
  if (r.contains("sequence")) s.sequence = readSequence(r["sequence"], "rates.sequence");
  if (r.contains("start")) readVector(r["start"], "rates.start", s.startDeg);
  readIfPresent(r, "step", "rates", s.stepSeconds);
  readIfPresent(r, "duration", "rates", s.duration);
  readIfPresent(r, "time", "rates", s.time);
  readIfPresent(r, "speed", "rates", s.speed);
}

nlohmann::ordered_json RatesLab::writeSection(const AppState& state) const {
  const RatesState& s = state.section<RatesState>();
  const auto array = [](const Eigen::Vector3d& v) { return nlohmann::json{v[0], v[1], v[2]}; };
  return {{"omega", array(s.omegaDegPerS)},
          {"sequence", s.sequence.name()},
          {"start", array(s.startDeg)},
          {"step", s.stepSeconds},
          {"duration", s.duration},
          {"time", s.time},
          {"speed", s.speed}};
}

void RatesLab::validate(const AppState& state) const {
  const RatesState& s = state.section<RatesState>();
  if (!s.omegaDegPerS.allFinite()) throw StateError("rates.omega must be finite");
  for (double angle : s.startDeg) checkAngle(angle, "rates.start");
  if (s.omegaDegPerS.cwiseAbs().maxCoeff() > kMaxRateDegPerS) {
    throw StateError("rates.omega must be within ±360 °/s");
  }
  if (!(s.stepSeconds >= kMinStep && s.stepSeconds <= kMaxStep)) {
    throw StateError("rates.step must be within [0.001, 0.1] s");
  }
  if (!(s.duration > 0.0 && s.duration <= kMaxDuration)) {
    throw StateError("rates.duration must be within (0, 120] s");
  }
  if (s.duration / s.stepSeconds > kMaxSteps) {
    throw StateError("rates.duration / rates.step must be at most 120000 steps");
  }
  if (!(s.time >= 0.0 && s.time <= s.duration)) {
    throw StateError("rates.time must be within [0, rates.duration], got " + numberText(s.time));
  }
  if (!(s.speed >= kMinSpeed && s.speed <= kMaxSpeed)) {
    throw StateError("rates.speed must be within [0.1, 10]");
  }
}

std::unique_ptr<LabView> RatesLab::view(const AppState& state) const {
  return std::make_unique<RatesView>(state.section<RatesState>(),
                                     runOf(state.section<RatesState>()), concealed());
}

void RatesLab::drawControls(AppState& state, ui::Widgets& widgets) const {
  rates::drawControls(state.section<RatesState>(), widgets);
}

scene::Camera RatesLab::autoCamera(const AppState&, float aspect) const {
  return rates::autoCamera(aspect);
}

std::vector<CameraPreset> RatesLab::cameraPresets() const { return autoSideTopPresets(); }

scene::Camera RatesLab::presetCamera(CameraView view, const AppState& state, float aspect) const {
  return autoSideTopCamera(view, autoCamera(state, aspect), scene::kGimbalCenter, 17.0f);
}

const std::vector<Parameter>& RatesLab::parameters() const {
  static const std::vector<Parameter> list = {timeParameter(kMaxDuration)};
  return list;
}

std::vector<LabKey> RatesLab::keys() { return timeKeys(kTimeKeyStep); }

}  // namespace gimbal::labs::rates
