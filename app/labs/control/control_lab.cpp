#include "labs/control/control_lab.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "labs/camera_presets.hpp"
#include "labs/control/control_panel.hpp"
#include "labs/control/control_scene.hpp"
#include "labs/control/control_state.hpp"
#include "state/json_fields.hpp"
#include "text/number_text.hpp"

namespace gimbal::labs::control {

namespace {

using namespace json_fields;

// The ',' and '.' keys step the time shown by this much.
constexpr double kTimeKeyStep = 0.5;

void readAttitude(const Json& j, const std::string& where, AxisAngleDeg& out) {
  checkKeys(j, "\"" + where + "\"", {"axis", "angle"});
  if (j.contains("axis")) readVector(j["axis"], where + ".axis", out.axis);
  readIfPresent(j, "angle", where, out.angleDeg);
}

nlohmann::ordered_json attitudeJson(const AxisAngleDeg& a) {
  return {{"axis", toArray(a.axis)}, {"angle", a.angleDeg}};
}

void readGains(const Json& kd, ControlState& s) {
  if (!kd.is_array() || (kd.size() != 1 && kd.size() != 3)) {
    throw StateError("control.kd must be an array of 1 number (K_d = D·1) or 3 (a diagonal)");
  }
  s.kdPerAxis = kd.size() == 3;
  for (int i = 0; i < 3; ++i) s.kd[i] = readNumber(kd[s.kdPerAxis ? i : 0], "control.kd");
}

void requireFinite(const Eigen::Vector3d& v, const char* what) {
  if (!v.allFinite()) throw StateError(std::string(what) + " must be finite");
}

void requireWithin(double v, double min, double max, const std::string& what,
                   const char* unit = "") {
  if (!(v >= min && v <= max)) {
    throw StateError(what + " must be within [" + numberText(min) + ", " + numberText(max) + "]" +
                     unit + ", got " + numberText(v));
  }
}

void requirePositive(double v, const char* what) {
  if (!(v > 0.0 && std::isfinite(v))) {
    throw StateError(std::string(what) + " must be > 0, got " + numberText(v));
  }
}

void validateAttitude(const AxisAngleDeg& a, const std::string& where) {
  requireFinite(a.axis, (where + ".axis").c_str());
  // Compared, not measured: the norm of (1e-200, 0, 0) underflows to 0.
  if (a.axis.cwiseAbs().maxCoeff() == 0.0) throw StateError(where + ".axis must be nonzero");
  checkAngle(a.angleDeg, where + ".angle");
}

}  // namespace

void ControlLab::readSection(const nlohmann::json& c, AppState& state) const {
  ControlState& s = state.section<ControlState>();
  checkKeys(c, "\"control\"",
            {"inertia", "k", "kd", "start", "start_rates", "desired", "law", "h", "duration", "t",
             "compare"});
  if (c.contains("inertia")) readVector(c["inertia"], "control.inertia", s.inertia);
  readIfPresent(c, "k", "control", s.k);
  if (c.contains("kd")) readGains(c["kd"], s);
  if (c.contains("start")) readAttitude(c["start"], "control.start", s.start);
  if (c.contains("start_rates")) readVector(c["start_rates"], "control.start_rates", s.startRates);
  if (c.contains("desired")) readAttitude(c["desired"], "control.desired", s.desired);
  if (c.contains("law")) {
    const Json& law = c["law"];
    if (law == lawName(ControlLaw::Plain)) {
      s.law = ControlLaw::Plain;
    } else if (law == lawName(ControlLaw::SignEta)) {
      s.law = ControlLaw::SignEta;
    } else {
      throw StateError("unknown control.law " + describe(law) + "; valid: plain, sign-eta");
    }
  }
  readIfPresent(c, "h", "control", s.h);
  readIfPresent(c, "duration", "control", s.duration);
  readIfPresent(c, "t", "control", s.time);
  readIfPresent(c, "compare", "control", s.compare);
}

nlohmann::ordered_json ControlLab::writeSection(const AppState& state) const {
  const ControlState& s = state.section<ControlState>();
  return {{"inertia", toArray(s.inertia)},
          {"k", s.k},
          {"kd", s.kdPerAxis ? toArray(s.kd) : Json::array({s.kd[0]})},
          {"start", attitudeJson(s.start)},
          {"start_rates", toArray(s.startRates)},
          {"desired", attitudeJson(s.desired)},
          {"law", lawName(s.law)},
          {"h", s.h},
          {"duration", s.duration},
          {"t", s.time},
          {"compare", s.compare}};
}

void ControlLab::validate(const AppState& state) const {
  const ControlState& s = state.section<ControlState>();
  for (double v : s.inertia) {
    requireWithin(v, kMinInertia, kMaxInertia, "control.inertia");
  }
  requirePositive(s.k, "control.k");
  for (double v : s.kdDiagonal()) requirePositive(v, "control.kd");
  validateAttitude(s.start, "control.start");
  requireFinite(s.startRates, "control.start_rates");
  validateAttitude(s.desired, "control.desired");
  requireWithin(s.h, kMinStep, kMaxStep, "control.h", " s");
  if (const double longest = longestStableStep(s); !(s.h <= longest)) {
    throw StateError("control.h = " + numberText(s.h) +
                     " s is too long for this body and these gains: RK4 is stable up to " +
                     numberText(longest) + " s here (docs/math.md §5)");
  }
  requireWithin(s.duration, s.h, kMaxDuration, "control.duration", " s");
  const double steps = stepCount(s.h, s.duration);
  if (steps > kMaxSteps) {
    throw StateError("control.duration / control.h is " + numberText(steps) + " steps; at most " +
                     numberText(kMaxSteps) + " are allowed");
  }
  requireWithin(s.time, 0.0, s.duration, "control.t", " s (the run's duration)");
}

scene::Scene ControlView::scene(const scene::Camera& camera) const {
  return buildScene(model_, camera, hidden_ & kWholeTurn);
}

void ControlView::drawReadout(const ui::PanelStyle& style) const {
  control::drawReadout(model_, style, hidden_);
}

const ControlModel& ControlView::of(const LabView& view) {
  return dynamic_cast<const ControlView&>(view).model();
}

std::shared_ptr<const ControlRun> ControlLab::run(const ControlState& state, ControlLaw law) const {
  return cache_.run(state, law);
}

std::unique_ptr<LabView> ControlLab::view(const AppState& state) const {
  ControlModel m;
  m.state = state.section<ControlState>();
  m.run = run(m.state, m.state.law);
  if (m.state.compare) m.other = run(m.state, otherLaw(m.state.law));
  m.index = m.run->indexAt(m.state.time);
  return std::make_unique<ControlView>(std::move(m), concealed());
}

void ControlLab::drawControls(AppState& state, ui::Widgets& widgets) const {
  control::drawControls(state.section<ControlState>(), widgets);
}

scene::Camera ControlLab::autoCamera(const AppState&, float aspect) const {
  return control::autoCamera(aspect);
}

std::vector<CameraPreset> ControlLab::cameraPresets() const { return autoSideTopPresets(); }

scene::Camera ControlLab::presetCamera(CameraView view, const AppState& state, float aspect) const {
  return autoSideTopCamera(view, autoCamera(state, aspect), Eigen::Vector3f::Zero(), 16.0f);
}

const std::vector<Parameter>& ControlLab::parameters() const {
  static const std::vector<Parameter> list = {timeParameter(kMaxDuration)};
  return list;
}

std::vector<LabKey> ControlLab::keys() {
  std::vector<LabKey> keys = timeKeys(kTimeKeyStep);
  keys.insert(keys.end(),
              {
                  {'S', false, "S", "law: plain / sign(η_e)",
                   [](AppState& s) {
                     s.section<ControlState>().law = otherLaw(s.section<ControlState>().law);
                   }},
                  {'C', false, "C", "compare: the other law as a second ghost",
                   [](AppState& s) {
                     s.section<ControlState>().compare = !s.section<ControlState>().compare;
                   }},
              });
  return keys;
}

}  // namespace gimbal::labs::control
