// The attitude-control lab without GL: its state section, its cached runs against fresh
// runs of the core, the lessons' numbers from the live runs (docs/math.md §5),
// its play, and what its scene shows.
#include "labs/control/control_lab.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/attitude.hpp"
#include "labs/control/control_scene.hpp"
#include "labs/control/control_state.hpp"
#include "labs/registry.hpp"
#include "labs/state_file.hpp"
#include "lesson_step.hpp"
#include "scene/spacecraft.hpp"

namespace gimbal::labs::control {
namespace {

const ControlLab& lab() { return dynamic_cast<const ControlLab&>(registry().of("control")); }

AppState controlState() {
  AppState s;
  s.lab = "control";
  return s;
}

// A copy: the view, often a temporary, owns the model it refers to.
ControlModel modelOf(const LabView& view) { return ControlView::of(view); }

scene::Scene sceneOf(const AppState& s) {
  return lab().view(s)->scene(lab().cameraFor(s, 16.0f / 9));
}

std::size_t instancesOf(const scene::Scene& s, const std::shared_ptr<const scene::Mesh>& mesh) {
  std::size_t n = 0;
  for (const scene::MeshInstance& m : s.meshes) n += m.mesh == mesh ? 1 : 0;
  return n;
}

const scene::LineBatch* batchTagged(const scene::Scene& s, const std::string& tag) {
  for (const scene::LineBatch& b : s.lines) {
    if (b.tag == tag) return &b;
  }
  return nullptr;
}

// Every number of two samples, bit for bit.
void expectSameSample(const SimulationSample& a, const SimulationSample& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.state.q.toVector(), b.state.q.toVector()) << "t = " << a.t;
  EXPECT_EQ(a.state.omega, b.state.omega) << "t = " << a.t;
  EXPECT_EQ(a.V, b.V) << "t = " << a.t;
  EXPECT_EQ(a.qe.toVector(), b.qe.toVector()) << "t = " << a.t;
  EXPECT_EQ(a.torque, b.torque) << "t = " << a.t;
  EXPECT_EQ(a.Vdot, b.Vdot) << "t = " << a.t;
  EXPECT_EQ(a.angleTurned, b.angleTurned) << "t = " << a.t;
}

// The core's run for these settings, from scratch.
SimulationResult freshRun(const ControlState& s, ControlLaw law, double duration) {
  return simulateAttitude(bodyOf(s), controllerOf(s, law), startOf(s), s.h, duration);
}

// --- the state section ------------------------------------------------------------------

TEST(ControlState, EveryFieldRoundTripsThroughTheStateFile) {
  AppState s = controlState();
  ControlState& c = s.section<ControlState>();
  c.inertia = {0.5, 4.0, 9.5};
  c.k = 0.7;
  c.kd = {0.3, 1.5, 4.0};
  c.kdPerAxis = true;
  c.start = {{1.0, -2.0, 0.5}, -120.0};
  c.startRates = {0.1, -0.2, 0.3};
  c.desired = {{0.0, 1.0, 0.0}, 45.0};
  c.law = ControlLaw::SignEta;
  c.h = 0.005;
  c.duration = 50.0;
  c.time = 12.25;
  c.compare = true;
  const ControlState loaded =
      labs::stateFromJson(labs::stateToJson(s), AppState{}).section<ControlState>();
  EXPECT_EQ(loaded.inertia, c.inertia);
  EXPECT_EQ(loaded.k, c.k);
  EXPECT_EQ(loaded.kd, c.kd);
  EXPECT_TRUE(loaded.kdPerAxis);
  EXPECT_EQ(loaded.start.axis, c.start.axis);
  EXPECT_EQ(loaded.start.angleDeg, c.start.angleDeg);
  EXPECT_EQ(loaded.startRates, c.startRates);
  EXPECT_EQ(loaded.desired.axis, c.desired.axis);
  EXPECT_EQ(loaded.desired.angleDeg, c.desired.angleDeg);
  EXPECT_EQ(loaded.law, ControlLaw::SignEta);
  EXPECT_EQ(loaded.h, c.h);
  EXPECT_EQ(loaded.duration, c.duration);
  EXPECT_EQ(loaded.time, c.time);
  EXPECT_TRUE(loaded.compare);
}

TEST(ControlState, AScalarKdIsWrittenAsOneNumberAndReadAsDTimesOne) {
  const nlohmann::json doc = nlohmann::json::parse(labs::stateToJson(controlState()));
  EXPECT_EQ(doc["control"]["kd"], nlohmann::json::array({2.0}));
  const ControlState c =
      labs::stateFromJson(R"({"control": {"kd": [0.5]}})", AppState{}).section<ControlState>();
  EXPECT_FALSE(c.kdPerAxis);
  EXPECT_EQ(c.kdDiagonal(), Eigen::Vector3d::Constant(0.5));
}

TEST(ControlState, TheDefaultsAreTheExampleOfTheNotes) {
  // docs/math.md §5: I = diag(1, 2, 3), k = 1, K_d = 2·1, at rest 350° about z, h = 0.01 s.
  const ControlState c;
  EXPECT_EQ(c.inertia, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(c.k, 1.0);
  EXPECT_EQ(c.kdDiagonal(), Eigen::Vector3d::Constant(2.0));
  EXPECT_EQ(c.start.axis, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(c.start.angleDeg, 350.0);
  EXPECT_EQ(c.startRates, Eigen::Vector3d::Zero());
  EXPECT_EQ(c.desired.angleDeg, 0.0);
  EXPECT_EQ(c.law, ControlLaw::Plain);
  EXPECT_EQ(c.h, 0.01);
}

struct BadSection {
  const char* name;
  const char* json;  // the "control" section
  const char* messagePart;
  friend void PrintTo(const BadSection& b, std::ostream* os) { *os << b.name; }
};

class ControlStateErrors : public ::testing::TestWithParam<BadSection> {};

TEST_P(ControlStateErrors, AreRejectedNamingTheValue) {
  const std::string text =
      std::string(R"({"scene": "control", "control": )") + GetParam().json + "}";
  try {
    labs::stateFromJson(text, AppState{});
    FAIL() << "accepted " << text;
  } catch (const StateError& e) {
    EXPECT_NE(std::string(e.what()).find(GetParam().messagePart), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ControlStateErrors,
    ::testing::Values(
        BadSection{"InertiaTooSmall", R"({"inertia": [0.05, 1, 1]})",
                   "control.inertia must be within [0.1, 10]"},
        BadSection{"InertiaTooLarge", R"({"inertia": [1, 1, 10.5]})", "got 10.5"},
        BadSection{"InertiaNotThree", R"({"inertia": [1, 2]})", "array of 3"},
        BadSection{"KZero", R"({"k": 0})", "control.k must be > 0"},
        BadSection{"KNegative", R"({"k": -1})", "control.k must be > 0"},
        BadSection{"KdZero", R"({"kd": [0]})", "control.kd must be > 0"},
        BadSection{"KdNegativeOnOneAxis", R"({"kd": [1, -1, 1]})", "control.kd must be > 0"},
        BadSection{"KdTwoNumbers", R"({"kd": [1, 2]})", "1 number"},
        BadSection{"ZeroStartAxis", R"({"start": {"axis": [0, 0, 0]}})",
                   "control.start.axis must be nonzero"},
        BadSection{"ZeroDesiredAxis", R"({"desired": {"axis": [0, 0, 0], "angle": 10}})",
                   "control.desired.axis must be nonzero"},
        BadSection{"StartNotAnObject", R"({"start": 350})", "must be a JSON object"},
        BadSection{"StartRatesNotNumbers", R"({"start_rates": [0, "fast", 0]})",
                   "must be a number"},
        BadSection{"UnknownLaw", R"({"law": "bang-bang"})", "valid: plain, sign-eta"},
        BadSection{"StepTooSmall", R"({"h": 0.00001})", "control.h must be within [0.0001, 0.1]"},
        BadSection{"StepTooLarge", R"({"h": 0.2})", "control.h must be within"},
        BadSection{"RunTooLong", R"({"duration": 121})", "control.duration must be within"},
        BadSection{"TooManySteps", R"({"h": 0.0001, "duration": 30})", "300000 steps"},
        BadSection{"TimePastTheRun", R"({"t": 31})", "control.t must be within [0, 30]"},
        BadSection{"TimeNegative", R"({"t": -1})", "control.t must be within"},
        BadSection{"UnknownKey", R"({"gain": 1})", "unknown key 'gain'"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ControlState, NonFiniteValuesAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::function<void(ControlState&)>> breaks = {
      [&](ControlState& c) { c.inertia[1] = nan; },
      [&](ControlState& c) { c.k = inf; },
      [&](ControlState& c) { c.kd[0] = nan; },
      [&](ControlState& c) { c.start.axis[2] = inf; },
      [&](ControlState& c) { c.start.angleDeg = nan; },
      [&](ControlState& c) { c.startRates[0] = inf; },
      [&](ControlState& c) { c.desired.angleDeg = inf; },
      [&](ControlState& c) { c.time = nan; },
  };
  for (std::size_t i = 0; i < breaks.size(); ++i) {
    AppState s = controlState();
    breaks[i](s.section<ControlState>());
    EXPECT_THROW(labs::validateState(s), StateError) << "case " << i;
  }
}

// --- the runs ---------------------------------------------------------------------------

TEST(ControlRuns, ScrubbingTheTimeOrComparingKeepsTheRun) {
  AppState s = controlState();
  s.section<ControlState>().time = 5.0;
  const std::unique_ptr<LabView> first = lab().view(s);
  s.section<ControlState>().time = 20.0;
  s.section<ControlState>().compare = true;
  const std::unique_ptr<LabView> later = lab().view(s);
  EXPECT_EQ(modelOf(*first).run, modelOf(*later).run);
  ASSERT_NE(modelOf(*later).other, nullptr);
  EXPECT_EQ(modelOf(*later).other->law, ControlLaw::SignEta);
  s.section<ControlState>().k = 1.5;  // a setting: a new run
  EXPECT_NE(modelOf(*lab().view(s)).run, modelOf(*first).run);
}

TEST(ControlRuns, TheCachedRunHasTheBitsOfAFreshRun) {
  AppState s = controlState();
  s.section<ControlState>().startRates = {0.05, -0.1, 0.02};
  s.section<ControlState>().inertia = {1.5, 2.0, 0.8};
  for (ControlLaw law : {ControlLaw::Plain, ControlLaw::SignEta, ControlLaw::Plain}) {
    s.section<ControlState>().law = law;
    s.section<ControlState>().k = 2.0;
    lab().view(s);  // another setting goes through the cache in between
    s.section<ControlState>().k = 1.0;
    const auto kept = modelOf(*lab().view(s)).run;
    const ControlRun& run = *kept;
    const SimulationResult fresh =
        freshRun(s.section<ControlState>(), law, s.section<ControlState>().duration);
    ASSERT_EQ(run.result.samples.size(), fresh.samples.size());
    for (std::size_t i = 0; i < fresh.samples.size(); ++i) {
      expectSameSample(run.sample(i), fresh.samples[i]);
    }
  }
}

TEST(ControlRuns, TheFrameAtTimeTIsTheLastSampleOfAFreshRunToT) {
  AppState s = controlState();
  for (double t : {0.0, 0.005, 7.3, 16.0, 30.0}) {
    s.section<ControlState>().time = t;
    const std::unique_ptr<LabView> view = lab().view(s);
    const SimulationSample& shown = modelOf(*view).now();
    const SimulationResult fresh =
        freshRun(s.section<ControlState>(), s.section<ControlState>().law, t);
    expectSameSample(shown, fresh.samples.back());
    EXPECT_GE(shown.t, t);
    EXPECT_LT(shown.t, t + s.section<ControlState>().h);
  }
}

TEST(ControlRuns, VNeverRisesAndItsFiniteDifferenceIsMinusOmegaKdOmega) {
  for (ControlLaw law : {ControlLaw::Plain, ControlLaw::SignEta}) {
    const ControlRun& run = *lab().run(ControlState{}, law);
    EXPECT_LE(run.result.maxLyapunovIncrease, 0.0) << lawName(law);
    // V̇ = −ωᵀK_dω (§5): the central differences of V agree to the step's truncation.
    for (std::size_t i = 1; i + 1 < run.V.size(); ++i) {
      ASSERT_NEAR(run.VdotDifference[i], run.Vdot[i], 1e-5)
          << lawName(law) << " t = " << run.time[i];
    }
    EXPECT_LT(run.largestVdotGap, 1e-5);
  }
}

TEST(ControlRuns, TheTurnLeftToGoIsTheLongWayForThePlainLaw) {
  const ControlState c;
  const ControlRun& plain = *lab().run(c, ControlLaw::Plain);
  const ControlRun& sign = *lab().run(c, ControlLaw::SignEta);
  // 350° about z: the plain law has 350° to go, sign(η_e) the other 10°.
  EXPECT_NEAR(plain.toGoDeg.front(), 350.0, 1e-9);
  EXPECT_NEAR(sign.toGoDeg.front(), 10.0, 1e-9);
  const RemainingTurn plainTurn = remainingTurn(plain.controller, plain.sample(0).qe);
  const RemainingTurn signTurn = remainingTurn(sign.controller, sign.sample(0).qe);
  EXPECT_TRUE(plainTurn.axis.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(signTurn.axis.isApprox(-Eigen::Vector3d::UnitZ()));
  // Turning back by what is left reaches the desired attitude either way.
  for (const RemainingTurn& turn : {plainTurn, signTurn}) {
    const EulerParams back = EulerParams::fromAxisAngle(turn.axis, -turn.angle);
    const EulerParams reached = attitudeOf(c.start) * back;
    EXPECT_NEAR(std::abs(reached.eta), 1.0, 1e-12);
  }
}

// --- the lessons ------------------------------------------------------------------------

// Sets up the lesson step with this title, as the lessons panel does.
AppState setUpStep(const std::string& title) {
  const AppState s = test::lessonStepState(title);
  EXPECT_EQ(s.lab, "control") << title;
  return s;
}

TEST(ControlLessons, From350DegreesThePlainLawUnwindsAndSignEtaTurnsTheShortWay) {
  const AppState s = setUpStep("350° about z");
  EXPECT_TRUE(s.section<ControlState>().compare);
  ASSERT_NO_THROW(labs::validateState(s));
  // §5: about 351° against about 10° over the 30 s run.
  const double plain = lab().run(s.section<ControlState>(), ControlLaw::Plain)->turnedDeg.back();
  const double sign = lab().run(s.section<ControlState>(), ControlLaw::SignEta)->turnedDeg.back();
  EXPECT_GT(plain, 340.0);
  EXPECT_LT(plain, 360.0);
  EXPECT_GT(sign, 9.0);
  EXPECT_LT(sign, 15.0);
}

TEST(ControlLessons, ASmallKdSettlesLaterThanTheDefault) {
  const AppState s = setUpStep("A small K_d");
  ASSERT_NO_THROW(labs::validateState(s));
  ASSERT_LT(s.section<ControlState>().kd[0], 1.0);
  const std::optional<double> slow =
      lab().run(s.section<ControlState>(), s.section<ControlState>().law)->settledFrom(1.0);
  ControlState reference = s.section<ControlState>();
  reference.kd.fill(2.0);
  const std::optional<double> fast =
      lab().run(reference, s.section<ControlState>().law)->settledFrom(1.0);
  ASSERT_TRUE(fast.has_value());
  EXPECT_TRUE(!slow || *slow > 2 * *fast) << *fast;
}

// --- the sweep --------------------------------------------------------------------------

TEST(ControlPlay, RunsTheTimeAtWallClockSpeedAndStopsAtTheEnd) {
  ControlLab player;
  AppState s = controlState();
  player.setPlaying(s, true);
  player.step(s, 12.5, {});
  EXPECT_EQ(s.section<ControlState>().time, 12.5);
  player.step(s, 100.0, {});
  EXPECT_EQ(s.section<ControlState>().time, s.section<ControlState>().duration);
  EXPECT_FALSE(player.playing());
  player.setPlaying(s, true);  // at the end, play starts the run again
  EXPECT_EQ(s.section<ControlState>().time, 0.0);
}

// --- the scene --------------------------------------------------------------------------

TEST(ControlScene, TheGhostAppearsOnlyWhenTheDesiredAttitudeDiffers) {
  const scene::SpacecraftModels& models = scene::spacecraftModels();
  AppState s = controlState();
  const scene::Scene start = sceneOf(s);
  EXPECT_EQ(instancesOf(start, models.body), 1u);
  ASSERT_EQ(instancesOf(start, models.desiredGhost), 1u);
  for (const scene::MeshInstance& m : start.meshes) {
    if (m.mesh != models.desiredGhost) continue;
    EXPECT_LT(m.material.opacity, 1.0f);  // translucent
    const Eigen::Matrix3f rotation = m.model.topLeftCorner<3, 3>();
    EXPECT_TRUE(rotation.isIdentity(1e-6f));  // the identity, as desired
  }
  // Already at the desired attitude and at rest: nothing moves and there is no ghost.
  s.section<ControlState>().start = {{1.0, 1.0, 0.0}, 30.0};
  s.section<ControlState>().desired = s.section<ControlState>().start;
  for (double t : {0.0, 15.0}) {
    s.section<ControlState>().time = t;
    EXPECT_EQ(instancesOf(sceneOf(s), models.desiredGhost), 0u) << t;
  }
  // Arrived: sign(η_e) from 350° is within 0.001° of the target at 30 s.
  s.section<ControlState>() = ControlState{};
  s.section<ControlState>().law = ControlLaw::SignEta;
  s.section<ControlState>().time = 30.0;
  EXPECT_EQ(instancesOf(sceneOf(s), models.desiredGhost), 0u);
  EXPECT_EQ(instancesOf(sceneOf(s), models.otherGhost), 0u);
  s.section<ControlState>().compare = true;  // the plain law is still 1.4° away then
  EXPECT_EQ(instancesOf(sceneOf(s), models.otherGhost), 1u);
}

TEST(ControlScene, TheNosePathGrowsWithTimeAndEndsAtTheNose) {
  AppState s = controlState();
  EXPECT_TRUE(batchTagged(sceneOf(s), kTagNosePath)->vertices.empty());
  s.section<ControlState>().time = 13.0;
  const scene::Scene scene = sceneOf(s);
  const scene::LineBatch* nose = batchTagged(scene, kTagNosePath);
  ASSERT_GE(nose->vertices.size(), 2u);
  const ControlModel model = modelOf(*lab().view(s));
  const SimulationSample& now = model.now();
  const Eigen::Vector3f tip = now.state.q.toActive().cast<float>() * scene::kNoseTip;
  EXPECT_TRUE(nose->vertices.back().position.isApprox(tip, 1e-5f));
  EXPECT_TRUE(nose->vertices.front().position.isApprox(
      attitudeOf(s.section<ControlState>().start).toActive().cast<float>() * scene::kNoseTip,
      1e-5f));
}

TEST(ControlScene, MidUnwindingTheBodySpinsBackAboutZAndTheEigenaxisIsZ) {
  AppState s = controlState();
  s.section<ControlState>().time = 13.0;
  const scene::Scene scene = sceneOf(s);
  // From +350° the plain law turns the long way: ω about −z, the axis of what is left ±z.
  const scene::LineBatch* rate = batchTagged(scene, kTagRate);
  ASSERT_NE(rate, nullptr);
  const Eigen::Vector3f shaft = rate->vertices[1].position - rate->vertices[0].position;
  EXPECT_LT(shaft.z(), -0.5f);
  EXPECT_LT(shaft.head<2>().norm(), 1e-4f);
  const scene::LineBatch* axis = batchTagged(scene, kTagEigenaxis);
  ASSERT_NE(axis, nullptr);
  const Eigen::Vector3f along = axis->vertices[1].position - axis->vertices[0].position;
  EXPECT_LT(along.head<2>().norm(), 1e-4f * along.norm());
}

}  // namespace
}  // namespace gimbal::labs::control
