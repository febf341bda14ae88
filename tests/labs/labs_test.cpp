// Every registered lab through the parts the app reaches it by: the state file, its view
// (scene and panels, on a bare ImGui context without GL), its sweep and its lessons.
#include <gtest/gtest.h>
#include <imgui.h>

#include <set>

#include "bare_imgui.hpp"
#include "core/euler.hpp"
#include "labs/control/control_state.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/gunner/gunner_lab.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/lessons.hpp"
#include "labs/panels.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "state/presets.hpp"

namespace gimbal::labs {
namespace {

// A state with every parameter of `lab` moved off its default, inside its range.
AppState distinctState(const Lab& lab) {
  AppState s;
  s.lab = lab.name();
  // Small values: inside every range, and different from every default.
  double value = 1.25;
  for (const Parameter& p : lab.parameters()) {
    p.field(s) = std::clamp(value, p.min, p.max);
    value += 0.75;
  }
  return s;
}

TEST(EveryLab, RoundTripsThroughTheStateFile) {
  for (const auto& lab : registry().all()) {
    const AppState s = distinctState(*lab);
    const std::string text = labs::stateToJson(s);
    const AppState loaded = labs::stateFromJson(text, AppState{});
    EXPECT_EQ(loaded.lab, lab->name()) << lab->name();
    EXPECT_EQ(labs::stateToJson(loaded), text) << lab->name();
    for (const Parameter& p : lab->parameters()) {
      AppState a = s, b = loaded;
      EXPECT_EQ(p.field(a), p.field(b)) << lab->name() << " " << p.name;
    }
  }
}

TEST(EveryLab, HasItsOwnNameAndParameterNames) {
  std::set<std::string> names;
  for (const auto& lab : registry().all()) {
    EXPECT_TRUE(names.insert(lab->name()).second) << lab->name();
    EXPECT_EQ(registry().named(lab->name()), lab.get());
    // `snapshot --sweep NAME` looks in the state's own lab first, so labs may share a
    // parameter's name ("time"), but within one lab each name is one parameter.
    std::set<std::string> parameters;
    for (const Parameter& p : lab->parameters()) {
      EXPECT_TRUE(parameters.insert(p.name).second) << lab->name() << " " << p.name;
    }
  }
  EXPECT_EQ(names.size(), registry().all().size());
}

class EveryLabPanels : public test::BareImGui {};

TEST_F(EveryLabPanels, ViewBuildsASceneAndThePanelsDrawIt) {
  for (const auto& lab : registry().all()) {
    const AppState s = distinctState(*lab);
    const std::unique_ptr<LabView> view = lab->view(s);
    const scene::Scene scene = view->scene(lab->cameraFor(s, 16.0f / 9));
    EXPECT_FALSE(scene.meshes.empty()) << lab->name();
    EXPECT_FALSE(scene.labels.empty()) << lab->name();
    EXPECT_TRUE(scene.camera.eye.isApprox(lab->autoCamera(s, 16.0f / 9).eye)) << lab->name();
    // An auto-sized window is measured, not drawn, on its first frame: the second counts.
    for (int frame = 0; frame < 2; ++frame) {
      ImGui::NewFrame();
      drawPanels(frameLayout(1280, 720, 1.0f, true, false), s, *view);
      ImGui::Render();
    }
    EXPECT_GT(ImGui::GetDrawData()->TotalVtxCount, 0) << lab->name();
  }
}

TEST(EveryLab, OffersItsAutomaticCameraFirstAndPresetsAroundItsSubject) {
  for (const auto& lab : registry().all()) {
    const std::vector<CameraPreset> presets = lab->cameraPresets();
    ASSERT_FALSE(presets.empty());
    EXPECT_EQ(presets.front().view, CameraView::Auto) << lab->name();
    const AppState s = distinctState(*lab);
    for (const CameraPreset& p : presets) {
      const scene::Camera c = lab->presetCamera(p.view, s, 16.0f / 9);
      EXPECT_GT((c.eye - c.target).norm(), 0.1f) << lab->name() << " " << p.name;
    }
  }
}

// The value of a lab's sweep `t` seconds after play began.
double sweptAt(Lab& lab, AppState& s, double t, double& (*field)(AppState&)) {
  lab.setPlaying(s, true);
  lab.step(s, t, {});
  return field(s);
}

TEST(Sweep, DwellsExactlyOnTheSingularAngles) {
  Labs labs;
  AppState s;
  const auto gunnerAt = [&](double t) {
    return sweptAt(labs.of("gunner"), s, t,
                   [](AppState& a) -> double& { return a.section<GunnerState>().elevationDeg; });
  };
  EXPECT_EQ(gunnerAt(0.0), 0.0);
  EXPECT_EQ(gunnerAt(3.5), 90.0);
  EXPECT_NEAR(gunnerAt(1.5), 45.0, 1e-12);
  EXPECT_EQ(gunnerAt(8.0 + 3.5), 90.0);  // it repeats
  const auto betaAt = [&](const char* sequence, double t) {
    s.section<GimbalState>().sequence = *EulerSequence::parse(sequence);
    return sweptAt(labs.of("gimbal"), s, t,
                   [](AppState& a) -> double& { return a.section<GimbalState>().betaDeg; });
  };
  EXPECT_EQ(betaAt("ZYX", 3.5), 90.0);
  EXPECT_EQ(betaAt("ZYX", 10.5), -90.0);
  EXPECT_EQ(betaAt("ZXZ", 3.5), 180.0);  // proper Euler: β = 0, 180°
  EXPECT_EQ(betaAt("ZXZ", 10.5), 0.0);
}

TEST(Lessons, EveryStepSetsUpAValidSceneAndTheLockStepsAreAtLock) {
  Labs labs;
  Lessons lessons(labs);
  int locked = 0, aiming = 0;
  for (int i = 0; i < lessons.stepCount(); ++i) {
    AppState s;
    lessons.go(i, s);
    EXPECT_NO_THROW(labs::validateState(s)) << "step " << i + 1;
    EXPECT_STREQ(labs.of(s.lab).name(), lessons.stepLab().name()) << "step " << i + 1;
    const auto& gunner = dynamic_cast<const gunner::GunnerLab&>(labs.of("gunner"));
    aiming += gunner.exercise.ready() ? 1 : 0;
    EXPECT_FALSE(gunner.exercise.running()) << "step " << i + 1;  // it waits for Space
    if (s.lab != "gimbal") continue;
    const EulerSequence& seq = s.section<GimbalState>().sequence;
    const Eigen::Vector3d angles(deg2rad(s.section<GimbalState>().alphaDeg),
                                 deg2rad(s.section<GimbalState>().betaDeg),
                                 deg2rad(s.section<GimbalState>().gammaDeg));
    const EulerSolution solution = matrixToEuler(seq, eulerToMatrix(seq, angles));
    // The Euler-parameter steps and the step-through's first and last stand away from any
    // lock: no lock banner over them.
    const std::string title = lessons.current().title;
    if (std::string(lessons.current().chapter) == "Euler parameters" ||
        title == "One turn at a time" || title == "Fixed axes, the other way round") {
      EXPECT_FALSE(solution.gimbalLock) << "step " << i + 1;
    } else {
      EXPECT_TRUE(solution.gimbalLock) << "step " << i + 1;
      // docs/math.md §1: α = 40°, γ = 15° give α−γ = 25° at +90° and α+γ = 55° at −90°.
      EXPECT_NEAR(rad2deg(solution.combinationValue),
                  s.section<GimbalState>().betaDeg > 0 ? 25.0 : 55.0, 1e-9);
      ++locked;
    }
  }
  // Turn 3 at the lock, β = 90°, the singular matrix, β = −90°, the traps between tools.
  EXPECT_EQ(locked, 5);
  EXPECT_EQ(aiming, 1);  // try-to-aim sets a pass up; the others take it away
}

}  // namespace
}  // namespace gimbal::labs

namespace gimbal::labs {
namespace {

// What the window records (Ctrl+R): one cycle of each lab's play as the states of its frames.
TEST(PlayFrames, OneCycleOfEachLabsPlayAtTheFramesRate) {
  Labs labs;
  AppState gunner = stateFromJson(presetJson("gunner-25"), AppState{});
  const std::vector<AppState> sweep = labs.of("gunner").playFrames(gunner, 25);
  ASSERT_EQ(sweep.size(), 200u);  // 0° → 90°, 1 s at the zenith, → 0°, 1 s: 8 s
  EXPECT_EQ(sweep[0].section<GunnerState>().elevationDeg, 0.0);
  EXPECT_EQ(sweep[75].section<GunnerState>().elevationDeg, 90.0);
  EXPECT_NEAR(sweep[50].section<GunnerState>().elevationDeg, 60.0, 1e-9);
  EXPECT_EQ(sweep[0].section<GunnerState>().azimuthDeg, 135.0);  // the rest as it was
  const AppState gimbal = stateFromJson(presetJson("gimbal-zyx"), AppState{});
  const std::vector<AppState> locks = labs.of("gimbal").playFrames(gimbal, 10);
  ASSERT_EQ(locks.size(), 140u);  // through +90° and −90°: 14 s
  EXPECT_EQ(locks[30].section<GimbalState>().betaDeg, 90.0);
  EXPECT_EQ(locks[100].section<GimbalState>().betaDeg, -90.0);
  // A run from 0 to its end, the end included.
  const AppState control = stateFromJson(presetJson("control-unwinding"), AppState{});
  const std::vector<AppState> run = labs.of("control").playFrames(control, 10);
  ASSERT_EQ(run.size(), 301u);
  EXPECT_EQ(run.front().section<ControlState>().time, 0.0);
  EXPECT_EQ(run.back().section<ControlState>().time, 30.0);
  for (const AppState& s : run) EXPECT_NO_THROW(validateState(s));
}

}  // namespace
}  // namespace gimbal::labs
