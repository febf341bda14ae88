#include "labs/state_file.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/euler.hpp"
#include "files/atomic_file.hpp"
#include "labs/registry.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

using namespace json_fields;

void readCamera(const Json& c, AppState& s) {
  if (c.is_string() && c.get_ref<const std::string&>() == "auto") {
    s.camera.reset();
    return;
  }
  checkKeys(c, "\"camera\" (or the string \"auto\")", {"eye", "target", "up", "fov"});
  scene::Camera camera = s.camera.value_or(scene::Camera{});
  Eigen::Vector3d eye = camera.eye.cast<double>(), target = camera.target.cast<double>(),
                  up = camera.up.cast<double>();
  double fov = camera.fovYDegrees;
  if (c.contains("eye")) readVector(c["eye"], "camera.eye", eye);
  if (c.contains("target")) readVector(c["target"], "camera.target", target);
  if (c.contains("up")) readVector(c["up"], "camera.up", up);
  readIfPresent(c, "fov", "camera", fov);
  checkCamera(eye, target, up, fov);
  camera.eye = eye.cast<float>();
  camera.target = target.cast<float>();
  camera.up = up.cast<float>();
  camera.fovYDegrees = static_cast<float>(fov);
  s.camera = camera;
}

}  // namespace

const char* labName(const std::string& lab) { return registry().of(lab).name(); }

void validateState(const AppState& s, const Labs& labs) {
  for (const auto& lab : labs.all()) lab->validate(s);
  if (s.camera) {
    checkCamera(s.camera->eye.cast<double>(), s.camera->target.cast<double>(),
                s.camera->up.cast<double>(), s.camera->fovYDegrees);
  }
}

AppState stateFromJson(const std::string& text, const AppState& base, const Labs& labs) {
  const Json doc = json_fields::parse(text);
  std::vector<std::string> keys = {"scene"};
  for (const auto& lab : labs.all()) keys.push_back(lab->name());
  keys.insert(keys.end(), {"camera", "panels"});
  checkKeys(doc, "the state", keys);
  AppState s = base;
  try {  // the readers check each type first; this is for what they may have missed
    if (doc.contains("scene")) {
      const Json& scene = doc["scene"];
      const Lab* lab =
          scene.is_string() ? labs.named(scene.get_ref<const std::string&>()) : nullptr;
      if (!lab) {
        throw StateError("unknown scene " + describe(scene) + "; valid: " + labs.namesText());
      }
      s.lab = lab->name();
    }
    for (const auto& lab : labs.all()) {
      if (doc.contains(lab->name())) lab->readSection(doc[lab->name()], s);
    }
    if (doc.contains("camera")) readCamera(doc["camera"], s);
    readIfPresent(doc, "panels", "the state", s.showPanels);
  } catch (const Json::exception& e) {
    throw StateError(messageOf(e));
  }
  validateState(s, labs);
  return s;
}

AppState loadStateFile(const std::string& path, const AppState& base) {
  std::string text;
  try {
    text = readFile(path, kMaxFileBytes);
  } catch (const FileError& e) {
    throw StateError(e.what());
  }
  try {
    return stateFromJson(text, base);
  } catch (const StateError& e) {
    throw StateError(path + ": " + e.what());
  }
}

std::string stateToJson(const AppState& s, int indent, const Labs& labs) {
  nlohmann::ordered_json doc;
  doc["scene"] = labs.of(s.lab).name();
  for (const auto& lab : labs.all()) doc[lab->name()] = lab->writeSection(s);
  if (s.camera) {
    doc["camera"] = {{"eye", toArray(s.camera->eye)},
                     {"target", toArray(s.camera->target)},
                     {"up", toArray(s.camera->up)},
                     {"fov", s.camera->fovYDegrees}};
  } else {
    doc["camera"] = "auto";
  }
  doc["panels"] = s.showPanels;
  return indent == kOneLine ? doc.dump() : doc.dump(indent) + "\n";
}

void saveStateFile(const std::string& path, const AppState& state) {
  writeFileAtomically(path, stateToJson(state));
}

void setUpFromPreset(AppState& state, const std::string& preset) {
  state = stateFromJson(presetJson(preset), state);
  state.camera.reset();
}

}  // namespace gimbal::labs
