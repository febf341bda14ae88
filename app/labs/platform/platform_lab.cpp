#include "labs/platform/platform_lab.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "labs/camera_presets.hpp"
#include "labs/platform/platform_panel.hpp"
#include "labs/platform/platform_scene.hpp"
#include "labs/platform/platform_state.hpp"
#include "state/json_fields.hpp"
#include "text/number_text.hpp"

namespace gimbal::labs::platform {

namespace {

using namespace json_fields;

constexpr double kTimeKeyStep = 0.5;  // s, the ',' and '.' keys
constexpr PlatformPath kPaths[] = {PlatformPath::PitchOver, PlatformPath::BarrelRoll,
                                   PlatformPath::Tumble, PlatformPath::Rates};

const char* viewName(PlatformView view) { return view == PlatformView::Three ? "three" : "four"; }

}  // namespace

scene::Scene PlatformLabView::scene(const scene::Camera& camera) const {
  return buildScene(model_, camera);
}

void PlatformLabView::drawReadout(const ui::PanelStyle& style) const {
  platform::drawReadout(model_, style, hidden_);
}

const PlatformModel& PlatformLabView::of(const LabView& view) {
  return dynamic_cast<const PlatformLabView&>(view).model();
}

void PlatformLab::readSection(const nlohmann::json& j, AppState& state) const {
  PlatformState& s = state.section<PlatformState>();
  checkKeys(j, "\"platform\"", {"path", "rates", "servo_limit", "view", "duration", "time"});
  if (j.contains("path")) {
    const Json& path = j["path"];
    const auto found = std::find_if(std::begin(kPaths), std::end(kPaths),
                                    [&](PlatformPath p) { return path == pathName(p); });
    if (found == std::end(kPaths)) {
      throw StateError("unknown platform.path " + describe(path) +
                       "; valid: pitch-over, barrel-roll, tumble, rates");
    }
    s.path = *found;
  }
  if (j.contains("rates")) readVector(j["rates"], "platform.rates", s.ratesDegPerS);
  readIfPresent(j, "servo_limit", "platform", s.servoLimitDegPerS);
  if (j.contains("view")) {
    const Json& view = j["view"];
    if (view != "three" && view != "four") {
      throw StateError("unknown platform.view " + describe(view) + "; valid: three, four");
    }
    s.view = view == "three" ? PlatformView::Three : PlatformView::Four;
  }
  readIfPresent(j, "duration", "platform", s.duration);
  readIfPresent(j, "time", "platform", s.time);
}

nlohmann::ordered_json PlatformLab::writeSection(const AppState& state) const {
  const PlatformState& s = state.section<PlatformState>();
  return {{"path", pathName(s.path)},
          {"rates", toArray(s.ratesDegPerS)},
          {"servo_limit", s.servoLimitDegPerS},
          {"view", viewName(s.view)},
          {"duration", s.duration},
          {"time", s.time}};
}

void PlatformLab::validate(const AppState& state) const {
  const PlatformState& s = state.section<PlatformState>();
  if (!s.ratesDegPerS.allFinite() || s.ratesDegPerS.cwiseAbs().maxCoeff() > kMaxRateDegPerS) {
    throw StateError("platform.rates must be within ±90 °/s");
  }
  if (!(s.servoLimitDegPerS >= kMinServoLimit && s.servoLimitDegPerS <= kMaxServoLimit)) {
    throw StateError("platform.servo_limit must be within [1, 360] °/s");
  }
  if (!(s.duration >= kMinDuration && s.duration <= kMaxDuration)) {
    throw StateError("platform.duration must be within [1, 120] s");
  }
  if (!(s.time >= 0.0 && s.time <= s.duration)) {
    throw StateError("platform.time must be within [0, platform.duration], got " +
                     numberText(s.time));
  }
}

std::unique_ptr<LabView> PlatformLab::view(const AppState& state) const {
  PlatformModel m;
  m.state = state.section<PlatformState>();
  m.run = runOf(state.section<PlatformState>());
  m.index = m.run->indexAt(state.section<PlatformState>().time);
  return std::make_unique<PlatformLabView>(std::move(m), concealed());
}

void PlatformLab::drawControls(AppState& state, ui::Widgets& widgets) const {
  platform::drawControls(state.section<PlatformState>(), widgets);
}

scene::Camera PlatformLab::autoCamera(const AppState&, float aspect) const {
  return platform::autoCamera(aspect);
}

std::vector<CameraPreset> PlatformLab::cameraPresets() const { return autoSideTopPresets(); }

scene::Camera PlatformLab::presetCamera(CameraView view, const AppState& state,
                                        float aspect) const {
  return autoSideTopCamera(view, autoCamera(state, aspect), Eigen::Vector3f::Zero(), 12.0f);
}

const std::vector<Parameter>& PlatformLab::parameters() const {
  static const std::vector<Parameter> list = {timeParameter(kMaxDuration)};
  return list;
}

std::vector<LabKey> PlatformLab::keys() {
  std::vector<LabKey> keys = timeKeys(kTimeKeyStep);
  keys.insert(keys.end(),
              {
                  {'G', false, "G", "show: 3 gimbals / 4 gimbals",
                   [](AppState& s) {
                     s.section<PlatformState>().view =
                         s.section<PlatformState>().view == PlatformView::Three
                             ? PlatformView::Four
                             : PlatformView::Three;
                   }},
                  {'M', false, "M", "path: the next of pitch-over, barrel-roll, tumble, rates",
                   [](AppState& s) {
                     s.section<PlatformState>().path =
                         kPaths[(static_cast<std::size_t>(s.section<PlatformState>().path) + 1) %
                                std::size(kPaths)];
                   }},
              });
  return keys;
}

}  // namespace gimbal::labs::platform
