#include "throwaway_lab.hpp"

#include <imgui.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/euler.hpp"
#include "labs/registry.hpp"
#include "scene/draw.hpp"
#include "scene/framing.hpp"
#include "scene/meshes.hpp"
#include "state/json_fields.hpp"

namespace gimbal::labs::throwaway {

namespace {

using namespace json_fields;

// What it shows: a bar along x on a sky, turned about z.
class ThrowawayView : public LabView {
 public:
  explicit ThrowawayView(const ThrowawayState& state) : state_(state) {}
  scene::Scene scene(const scene::Camera& camera) const override {
    static const auto bar =
        std::make_shared<const scene::Mesh>(scene::makeBox({2.0f, 0.3f, 0.3f}, {0.9f, 0.6f, 0.1f}));
    scene::Scene s;
    s.camera = camera;
    s.meshes.push_back(
        {bar, scene::placement(axisRotation(2, deg2rad(state_.angleDeg)), Eigen::Vector3f::Zero()),
         scene::Material{}});
    s.labels.push_back({Eigen::Vector3f(1.2f, 0, 0), "bar", {1, 1, 1, 1}});
    return s;
  }
  void drawReadout(const ui::PanelStyle&) const override {
    ImGui::Text("angle %.1f°", state_.angleDeg);
  }

 private:
  ThrowawayState state_;
};

}  // namespace

void ThrowawayLab::readSection(const nlohmann::json& j, AppState& state) const {
  checkKeys(j, "\"throwaway\"", {"angle"});
  readIfPresent(j, "angle", "throwaway", state.section<ThrowawayState>().angleDeg);
}

nlohmann::ordered_json ThrowawayLab::writeSection(const AppState& state) const {
  return {{"angle", state.section<ThrowawayState>().angleDeg}};
}

void ThrowawayLab::validate(const AppState& state) const {
  const double a = state.section<ThrowawayState>().angleDeg;
  if (!(std::abs(a) <= 180.0)) throw StateError("throwaway.angle must be within [-180, 180]");
}

std::unique_ptr<LabView> ThrowawayLab::view(const AppState& state) const {
  return std::make_unique<ThrowawayView>(state.section<ThrowawayState>());
}

void ThrowawayLab::drawControls(AppState& state, ui::Widgets& widgets) const {
  widgets.angle("angle", "angle", state.section<ThrowawayState>().angleDeg, -180.0, 180.0, true);
}

scene::Camera ThrowawayLab::autoCamera(const AppState&, float aspect) const {
  return scene::frameSphere(Eigen::Vector3f::Zero(), 1.5f, Eigen::Vector3f(0, -1, 2), aspect);
}

const std::vector<Parameter>& ThrowawayLab::parameters() const {
  static const std::vector<Parameter> list = {
      {"angle", "θ", [](AppState& s) -> double& { return s.section<ThrowawayState>().angleDeg; },
       -180.0, 180.0}};
  return list;
}

std::vector<Readout> ThrowawayLab::readouts() const {
  return {{"angle", "°", "the bar's angle θ", 0,
           [](const AppState& s) { return s.section<ThrowawayState>().angleDeg; }}};
}

std::unique_ptr<Labs> labsWithThrowaway() {
  std::vector<std::unique_ptr<Lab>> more;
  more.push_back(std::make_unique<ThrowawayLab>());
  return std::make_unique<Labs>(std::move(more));
}

}  // namespace gimbal::labs::throwaway
