#include "state/state_json.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/euler.hpp"
#include "files/atomic_file.hpp"
#include "labs/registry.hpp"

namespace gimbal {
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

const char* labName(const std::string& lab) { return labs::registry().of(lab).name(); }

void checkCamera(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                 const Eigen::Vector3d& up, double fovDegrees) {
  using namespace camera_limits;
  const auto range = [](double lo, double hi) {
    return "[" + numberText(lo) + ", " + numberText(hi) + "]";
  };
  for (const auto& [v, name] :
       {std::pair{&eye, "camera.eye"}, {&target, "camera.target"}, {&up, "camera.up"}}) {
    if (!v->allFinite()) throw StateError(std::string(name) + " must be finite");
  }
  if (!(fovDegrees >= kMinFovDegrees && fovDegrees <= kMaxFovDegrees)) {
    throw StateError("camera.fov must be within " + range(kMinFovDegrees, kMaxFovDegrees) +
                     " degrees, got " + numberText(fovDegrees));
  }
  if (target.cwiseAbs().maxCoeff() > kMaxTargetCoordinate) {
    throw StateError("camera.target must be within ±" + numberText(kMaxTargetCoordinate) +
                     " m in each coordinate");
  }
  const Eigen::Vector3d view = target - eye;
  const double distance = view.stableNorm();
  if (!(distance >= kMinDistance && distance <= kMaxDistance)) {
    throw StateError("camera.eye must be " + range(kMinDistance, kMaxDistance) +
                     " m from camera.target, got " + numberText(distance));
  }
  const double upLength = up.stableNorm();
  if (!(upLength >= kMinUpLength && upLength <= kMaxUpLength)) {
    throw StateError("camera.up must have a length within " + range(kMinUpLength, kMaxUpLength) +
                     ", got " + numberText(upLength));
  }
  if ((up / upLength).cross(view / distance).norm() < std::sin(deg2rad(kMinUpAngleDegrees))) {
    throw StateError("camera.up must be at least " + numberText(kMinUpAngleDegrees) +
                     " degrees off the view direction");
  }
}

void validateState(const AppState& s) {
  for (const auto& lab : labs::registry().all()) lab->validate(s);
  if (s.camera) {
    checkCamera(s.camera->eye.cast<double>(), s.camera->target.cast<double>(),
                s.camera->up.cast<double>(), s.camera->fovYDegrees);
  }
}

AppState stateFromJson(const std::string& text, const AppState& base) {
  const Json doc = json_fields::parse(text);
  const labs::Labs& labs = labs::registry();
  std::vector<std::string> keys = {"scene"};
  for (const auto& lab : labs.all()) keys.push_back(lab->name());
  keys.insert(keys.end(), {"camera", "panels"});
  checkKeys(doc, "the state", keys);
  AppState s = base;
  try {  // the readers check each type first; this is for what they may have missed
    if (doc.contains("scene")) {
      const Json& scene = doc["scene"];
      const labs::Lab* lab =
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
  validateState(s);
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

std::string stateToJson(const AppState& s, int indent) {
  nlohmann::ordered_json doc;
  doc["scene"] = labName(s.lab);
  for (const auto& lab : labs::registry().all()) doc[lab->name()] = lab->writeSection(s);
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

}  // namespace gimbal
