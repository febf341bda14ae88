#include "labs/interpolate/interpolate_lab.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "labs/camera_presets.hpp"
#include "labs/interpolate/interpolate_panel.hpp"
#include "labs/interpolate/interpolate_scene.hpp"
#include "labs/interpolate/interpolate_state.hpp"
#include "state/json_fields.hpp"
#include "text/number_text.hpp"

namespace gimbal::labs::interpolate {

namespace {

using namespace json_fields;

// The ',' and '.' keys step the time shown by this much.
constexpr double kTimeKeyStep = 0.25;

struct ShowName {
  InterpolationShow show;
  const char* name;
};
constexpr ShowName kShowNames[] = {{InterpolationShow::All, "all"},
                                   {InterpolationShow::Euler, "euler"},
                                   {InterpolationShow::Slerp, "slerp"},
                                   {InterpolationShow::Nlerp, "nlerp"}};

const char* showName(InterpolationShow show) {
  for (const ShowName& s : kShowNames) {
    if (s.show == show) return s.name;
  }
  return "";
}

InterpolationShow nextShow(InterpolationShow show) {
  return static_cast<InterpolationShow>((static_cast<std::size_t>(show) + 1) %
                                        std::size(kShowNames));
}

}  // namespace

scene::Scene InterpolateView::scene(const scene::Camera& camera) const {
  return buildScene(model_, camera);
}

void InterpolateView::drawReadout(const ui::PanelStyle& style) const {
  interpolate::drawReadout(model_, style, hidden_);
}

const InterpolateModel& InterpolateView::of(const LabView& view) {
  return dynamic_cast<const InterpolateView&>(view).model();
}

void InterpolateLab::readSection(const nlohmann::json& j, AppState& state) const {
  InterpolateState& s = state.section<InterpolateState>();
  checkKeys(j, "\"interpolate\"",
            {"sequence", "from", "to", "short_way", "show", "duration", "time"});
  if (j.contains("sequence")) s.sequence = readSequence(j["sequence"], "interpolate.sequence");
  if (j.contains("from")) readVector(j["from"], "interpolate.from", s.fromDeg);
  if (j.contains("to")) readVector(j["to"], "interpolate.to", s.toDeg);
  readIfPresent(j, "short_way", "interpolate", s.shortWay);
  if (j.contains("show")) {
    const Json& show = j["show"];
    const auto found = std::find_if(std::begin(kShowNames), std::end(kShowNames),
                                    [&](const ShowName& n) { return show == n.name; });
    if (found == std::end(kShowNames)) {
      throw StateError("unknown interpolate.show " + describe(show) +
                       "; valid: all, euler, slerp, nlerp");
    }
    s.show = found->show;
  }
  readIfPresent(j, "duration", "interpolate", s.duration);
  readIfPresent(j, "time", "interpolate", s.time);
}

nlohmann::ordered_json InterpolateLab::writeSection(const AppState& state) const {
  const InterpolateState& s = state.section<InterpolateState>();
  return {{"sequence", s.sequence.name()},
          {"from", toArray(s.fromDeg)},
          {"to", toArray(s.toDeg)},
          {"short_way", s.shortWay},
          {"show", showName(s.show)},
          {"duration", s.duration},
          {"time", s.time}};
}

void InterpolateLab::validate(const AppState& state) const {
  const InterpolateState& s = state.section<InterpolateState>();
  for (const Eigen::Vector3d* angles : {&s.fromDeg, &s.toDeg}) {
    if (!angles->allFinite() || angles->cwiseAbs().maxCoeff() > kMaxAngleDeg) {
      throw StateError("interpolate.from and interpolate.to must be within ±720°");
    }
  }
  if (!(s.duration >= kMinDuration && s.duration <= kMaxDuration)) {
    throw StateError("interpolate.duration must be within [0.5, 60] s");
  }
  if (!(s.time >= 0.0 && s.time <= s.duration)) {
    throw StateError("interpolate.time must be within [0, interpolate.duration], got " +
                     numberText(s.time));
  }
}

std::unique_ptr<LabView> InterpolateLab::view(const AppState& state) const {
  return std::make_unique<InterpolateView>(
      modelOf(state.section<InterpolateState>(), runOf(state.section<InterpolateState>())),
      concealed());
}

void InterpolateLab::drawControls(AppState& state, ui::Widgets& widgets) const {
  interpolate::drawControls(state.section<InterpolateState>(), widgets);
}

scene::Camera InterpolateLab::autoCamera(const AppState&, float aspect) const {
  return interpolate::autoCamera(aspect);
}

std::vector<CameraPreset> InterpolateLab::cameraPresets() const { return autoSideTopPresets(); }

scene::Camera InterpolateLab::presetCamera(CameraView view, const AppState& state,
                                           float aspect) const {
  return autoSideTopCamera(view, autoCamera(state, aspect), Eigen::Vector3f::Zero(), 15.0f);
}

const std::vector<Parameter>& InterpolateLab::parameters() const {
  static const std::vector<Parameter> list = {timeParameter(kMaxDuration)};
  return list;
}

std::vector<LabKey> InterpolateLab::keys() {
  std::vector<LabKey> keys = timeKeys(kTimeKeyStep);
  keys.insert(keys.end(), {
                              {'W', false, "W", "short way: flip q_B on / off",
                               [](AppState& s) {
                                 s.section<InterpolateState>().shortWay =
                                     !s.section<InterpolateState>().shortWay;
                               }},
                              {'V', false, "V", "show: all / Euler / slerp / nlerp",
                               [](AppState& s) {
                                 s.section<InterpolateState>().show =
                                     nextShow(s.section<InterpolateState>().show);
                               }},
                          });
  return keys;
}

}  // namespace gimbal::labs::interpolate
