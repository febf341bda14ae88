#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>

#include "core/euler.hpp"
#include "labs/gimbal/gimbal_lab.hpp"
#include "labs/gimbal/gimbal_model.hpp"
#include "labs/gimbal/gimbal_panel.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "scene/euler_axis.hpp"
#include "scene/euler_gimbal.hpp"
#include "scene/models.hpp"
#include "scene/turns_overlay.hpp"
#include "scene_queries.hpp"

namespace gimbal::scene {
namespace {

using namespace labs::gimbal_lab;
using testing::batches;
using testing::instancesOf;
using testing::labelContaining;
using testing::sceneOf;

AppState gimbal(const std::string& sequence, double a, double b, double c) {
  AppState s;
  s.lab = "gimbal";
  s.section<GimbalState>().sequence = *EulerSequence::parse(sequence);
  s.section<GimbalState>().alphaDeg = a;
  s.section<GimbalState>().betaDeg = b;
  s.section<GimbalState>().gammaDeg = c;
  return s;
}

Eigen::Matrix3d turn(char axis, double degrees) {
  const int i = axis == 'X' ? 0 : axis == 'Y' ? 1 : 2;
  return Eigen::AngleAxisd(deg2rad(degrees), Eigen::Vector3d::Unit(i)).toRotationMatrix();
}

// The independent peer: the sequence's matrix as a product of Eigen's own axis turns,
// intrinsic R_i(α)·R_j(β)·R_k(γ); extrinsic "xyz" = R_z(γ)·R_y(β)·R_x(α) (docs/math.md,
// Conventions).
Eigen::Matrix3d peer(const std::string& seq, double a, double b, double c) {
  const bool intrinsic = std::isupper(static_cast<unsigned char>(seq[0]));
  auto up = [](char ch) { return static_cast<char>(std::toupper(static_cast<unsigned char>(ch))); };
  if (intrinsic) return turn(seq[0], a) * turn(seq[1], b) * turn(seq[2], c);
  return turn(up(seq[2]), c) * turn(up(seq[1]), b) * turn(up(seq[0]), a);
}

const std::vector<std::string> kSequences{"ZYX", "XYZ", "YZX", "ZXZ", "XYX", "xyz", "zyz", "yxz"};

TEST(GimbalScene, AircraftAttitudeIsTheSequencesMatrix) {
  for (const std::string& seq : kSequences) {
    for (const auto& [a, b, c] : {std::tuple{30.0, 20.0, 10.0}, std::tuple{-75.0, 61.0, 140.0},
                                  std::tuple{40.0, 90.0, 15.0}}) {
      const Scene s = sceneOf(gimbal(seq, a, b, c));
      const auto aircraft = instancesOf(s, models().gimbalAircraft.get());
      ASSERT_EQ(aircraft.size(), 1u) << seq;
      const Eigen::Matrix3f R = aircraft[0]->model.topLeftCorner<3, 3>();
      const auto parsed = EulerSequence::parse(seq);
      ASSERT_TRUE(parsed);
      const Eigen::Matrix3d core =
          eulerToMatrix(*parsed, Eigen::Vector3d(deg2rad(a), deg2rad(b), deg2rad(c)));
      EXPECT_TRUE(R.isApprox(core.cast<float>(), 1e-6f)) << seq << " " << a << " " << b << " " << c;
      EXPECT_TRUE(R.isApprox(peer(seq, a, b, c).cast<float>(), 1e-5f)) << seq;
      EXPECT_TRUE(Eigen::Vector3f(aircraft[0]->model.topRightCorner<3, 1>())
                      .isApprox(scene::kGimbalCenter));
    }
  }
}

TEST(GimbalScene, AxlesAreTheGimbalAxesAndTheInnerOneIsABodyAxis) {
  for (const std::string& seq : kSequences) {
    const Scene s = sceneOf(gimbal(seq, 30, 50, -20));
    const auto axles = batches(s, scene::kTagAxle);
    ASSERT_EQ(axles.size(), 3u);
    const auto parsed = EulerSequence::parse(seq);
    const EulerSequence nested = parsed->toIntrinsic();
    const Eigen::Matrix3d R = peer(seq, 30, 50, -20);
    std::array<Eigen::Vector3f, 3> dirs;
    for (int n = 0; n < 3; ++n) {
      const auto& v = axles[static_cast<std::size_t>(n)]->vertices;
      dirs[static_cast<std::size_t>(n)] = (v[1].position - v[0].position).normalized();
      EXPECT_TRUE(((v[0].position + v[1].position) / 2).isApprox(scene::kGimbalCenter));
    }
    // a1 is the fixed first axis; a3 turns with the body: it is R's column k.
    EXPECT_TRUE(dirs[0].isApprox(Eigen::Vector3f::Unit(nested.axes[0]), 1e-5f)) << seq;
    EXPECT_TRUE(dirs[2].isApprox(R.col(nested.axes[2]).cast<float>(), 1e-5f)) << seq;
    // a2 is perpendicular to both neighbours (it turns with the outer ring only).
    EXPECT_NEAR(dirs[1].dot(dirs[0]), 0.0f, 1e-5f) << seq;
    EXPECT_NEAR(dirs[1].dot(dirs[2]), 0.0f, 1e-5f) << seq;
  }
}

bool hasHighlight(const Scene& s) {
  auto same = [](const Eigen::Vector3f& c) { return (c - kLockHighlight).norm() < 1e-6f; };
  for (const MeshInstance& m : s.meshes)
    for (const Vertex& v : m.mesh->vertices)
      if (same(v.color)) return true;
  for (const LineBatch& b : s.lines)
    for (const LineVertex& v : b.vertices)
      if (same(v.color.head<3>())) return true;
  return false;
}

TEST(GimbalScene, HighlightAppearsExactlyAtLock) {
  struct Case {
    const char* seq;
    double a, b, c;
    bool locked;
  };
  for (const Case& k :
       {Case{"ZYX", 40, 90, 15, true}, Case{"ZYX", 40, -90, 15, true},
        Case{"ZYX", 40, 89, 15, false}, Case{"ZYX", 30, 20, 10, false},
        Case{"ZXZ", 30, 0, 20, true}, Case{"ZXZ", 30, 180, 20, true}, Case{"ZXZ", 30, 1, 20, false},
        Case{"xyz", 10, 90, 70, true}, Case{"YXY", 0, 45, 0, false}}) {
    const Scene s = sceneOf(gimbal(k.seq, k.a, k.b, k.c));
    EXPECT_EQ(hasHighlight(s), k.locked) << k.seq << " " << k.a << " " << k.b << " " << k.c;
    // The highlighted axles are a1 and a3, and they are parallel.
    const auto axles = batches(s, scene::kTagAxle);
    ASSERT_EQ(axles.size(), 3u);
    for (std::size_t n = 0; n < 3; ++n) {
      const bool lit = (axles[n]->vertices[0].color.head<3>() - kLockHighlight).norm() < 1e-6f;
      EXPECT_EQ(lit, k.locked && n != 1) << k.seq << " axle " << n + 1;
    }
    if (k.locked) {
      const Eigen::Vector3f a1 = axles[0]->vertices[1].position - axles[0]->vertices[0].position;
      const Eigen::Vector3f a3 = axles[2]->vertices[1].position - axles[2]->vertices[0].position;
      EXPECT_LT(a1.normalized().cross(a3.normalized()).norm(), 1e-5f);
    }
  }
  AppState gunner;
  gunner.lab = "gunner";
  EXPECT_FALSE(hasHighlight(sceneOf(gunner)));
}

TEST(GimbalScene, LockLabelNamesTheDeterminedCombination) {
  // docs/math.md §1: α = 40°, γ = 15° give α−γ = 25° at β = +90° and α+γ = 55° at −90°.
  const Scene plus = sceneOf(gimbal("ZYX", 40, 90, 15));
  const Label* l = labelContaining(plus, "is determined");
  ASSERT_NE(l, nullptr);
  EXPECT_NE(l->text.find("only α−γ is determined = 25.0°"), std::string::npos) << l->text;

  const Scene minus = sceneOf(gimbal("ZYX", 40, -90, 15));
  l = labelContaining(minus, "is determined");
  ASSERT_NE(l, nullptr);
  EXPECT_NE(l->text.find("only α+γ is determined = 55.0°"), std::string::npos) << l->text;

  EXPECT_EQ(labelContaining(sceneOf(gimbal("ZYX", 40, 80, 15)), "is determined"), nullptr);
}

TEST(GimbalScene, OuterAndMiddleRingsFoldIntoOnePlaneAtLock) {
  // Ring planes hold their axle and the next one's; at lock a3 ∥ a1, so the outer and
  // middle rings share the plane of a1 and a2. Their tori's normals are model z.
  auto ringNormals = [](const Scene& s) {
    std::vector<Eigen::Vector3f> normals;
    for (std::size_t ring = 0; ring < 3; ++ring)
      for (const auto& mesh : models().gimbalRings[ring])
        for (const MeshInstance* m : instancesOf(s, mesh.get()))
          normals.push_back(m->model.block<3, 1>(0, 2));
    return normals;
  };
  const auto locked = ringNormals(sceneOf(gimbal("ZYX", 40, 90, 15)));
  ASSERT_EQ(locked.size(), 3u);
  EXPECT_LT(locked[0].cross(locked[1]).norm(), 1e-5f);
  const auto general = ringNormals(sceneOf(gimbal("ZYX", 40, 30, 15)));
  ASSERT_EQ(general.size(), 3u);
  EXPECT_GT(general[0].cross(general[1]).norm(), 0.4f);
}

TEST(GimbalScene, ProperEulerRingsOnTheSameAxisStillLookApartAndTheLabelsNameTheRings) {
  const Scene s = sceneOf(gimbal("ZXZ", 30, 40, 20));
  const auto axles = batches(s, scene::kTagAxle);
  ASSERT_EQ(axles.size(), 3u);
  const Eigen::Vector3f outer = axles[0]->vertices[0].color.head<3>();
  const Eigen::Vector3f inner = axles[2]->vertices[0].color.head<3>();
  EXPECT_GT((outer - inner).norm(), 0.3f);  // both Z, blue, in two shades
  Eigen::Index strongest;
  inner.maxCoeff(&strongest);
  EXPECT_EQ(strongest, 2);
  for (const char* name : {"outer a1 Z α", "middle a2 X β", "inner a3 Z γ"}) {
    EXPECT_NE(labelContaining(s, name), nullptr) << name;
  }
}

TEST(GimbalScene, ALessonCanKeepBackWhatTheLockDetermines) {
  const GimbalModel m = modelOf(gimbal("ZYX", 40, -90, 15).section<GimbalState>());
  const Camera camera = scene::eulerGimbalCamera(16.0f / 9);
  EXPECT_NE(labelContaining(scene::eulerGimbalScene(m, camera), "is determined"), nullptr);
  EXPECT_EQ(labelContaining(scene::eulerGimbalScene(m, camera, false), "is determined"), nullptr);
  EXPECT_NE(labelContaining(scene::eulerGimbalScene(m, camera, false), "gimbal lock"), nullptr);
}

TEST(GimbalScene, RingsAreColouredByTheirAxis) {
  const Scene s = sceneOf(gimbal("ZXZ", 30, 40, 20));
  const Models& m = models();
  // Outer about Z (blue), middle about X (red), inner about Z again.
  EXPECT_EQ(instancesOf(s, m.gimbalRings[0][2].get()).size(), 1u);
  EXPECT_EQ(instancesOf(s, m.gimbalRings[1][0].get()).size(), 1u);
  EXPECT_EQ(instancesOf(s, m.gimbalRings[2][2].get()).size(), 1u);
}

AppState turnByTurn(const std::string& seq, double a, double b, double c, double turns) {
  AppState s = gimbal(seq, a, b, c);
  s.section<GimbalState>().turns = turns;
  return s;
}

// The aircraft in the step-through is at the turns made: Eigen's product of them, the later
// angles not yet turned, for intrinsic and extrinsic strings of both kinds.
TEST(GimbalTurnsScene, TheBodyIsAtTheTurnsMade) {
  for (const std::string& seq : kSequences) {
    for (const auto& [turns, fa, fb, fc] :
         {std::tuple{0.0, 0.0, 0.0, 0.0}, std::tuple{1.0, 1.0, 0.0, 0.0},
          std::tuple{1.5, 1.0, 0.5, 0.0}, std::tuple{2.25, 1.0, 1.0, 0.25}}) {
      const Scene s = sceneOf(turnByTurn(seq, -75, 61, 140, turns));
      const auto aircraft = instancesOf(s, models().gimbalAircraft.get());
      ASSERT_EQ(aircraft.size(), 1u);
      const Eigen::Matrix3d R = aircraft[0]->model.topLeftCorner<3, 3>().cast<double>();
      EXPECT_TRUE(R.isApprox(peer(seq, -75 * fa, 61 * fb, 140 * fc), 1e-5)) << seq << " " << turns;
    }
  }
}

// The highlighted axis is the turn in progress (or the next), in the world: for Z-Y-X after
// turn 1, the moved y′ = Rz(α)·e_y; for extrinsic x-y-z always the fixed axis.
TEST(GimbalTurnsScene, TheTurnAxisIsTheMovedOrTheFixedAxis) {
  const auto direction = [](const Scene& s) {
    const auto turn = batches(s, kTagTurnAxis);
    EXPECT_FALSE(turn.empty());
    const LineBatch& b = *turn.front();
    return Eigen::Vector3d(
        (b.vertices[1].position - b.vertices[0].position).normalized().cast<double>());
  };
  const Eigen::Vector3d yPrime = turn('Z', 40) * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(std::abs(direction(sceneOf(turnByTurn("ZYX", 40, 30, 20, 1.5))).dot(yPrime)), 1.0,
              1e-6);
  EXPECT_NEAR(std::abs(direction(sceneOf(turnByTurn("xyz", 40, 30, 20, 1.5))).y()), 1.0, 1e-6);
  EXPECT_NE(labelContaining(sceneOf(turnByTurn("ZYX", 40, 30, 20, 1.5)), "turn 2 about y′"),
            nullptr);
  EXPECT_NE(labelContaining(sceneOf(turnByTurn("ZYX", 40, 30, 20, 2.0)), "next: turn 3 about x″"),
            nullptr);
  EXPECT_NE(labelContaining(sceneOf(turnByTurn("xyz", 40, 30, 20, 2.0)), "next: turn 3 about z "),
            nullptr);
}

// Each frame a turn left stays drawn, primed, once the body has moved on from it; the whole
// rotation draws none of the step-through.
TEST(GimbalTurnsScene, EarlierFramesArePrimedAndTheWholeRotationDrawsNone) {
  const Scene after2 = sceneOf(turnByTurn("ZYX", 40, 30, 20, 2.5));
  for (const char* name : {"x", "y′", "z″"}) {
    EXPECT_NE(labelContaining(after2, name), nullptr) << name;
  }
  EXPECT_EQ(labelContaining(sceneOf(turnByTurn("ZYX", 40, 30, 20, 1.0)), "x′"), nullptr)
      << "after exactly one turn the body's triad is x′y′z′";
  const Scene whole = sceneOf(turnByTurn("ZYX", 40, 30, 20, 3.0));
  EXPECT_TRUE(batches(whole, kTagTurnAxis).empty());
  EXPECT_TRUE(batches(whole, kTagTurnFrames).empty());
}

// At lock, before turn 3, its axis lies on turn 1's (magenta) unless a lesson asks where.
TEST(GimbalTurnsScene, AtLockTurnThreesAxisLandsOnTurnOnes) {
  for (const std::string& seq : {std::string("ZYX"), std::string("xyz"), std::string("ZXZ")}) {
    const double lock = seq == "ZXZ" ? 0.0 : 90.0;
    const Scene s = sceneOf(turnByTurn(seq, 40, lock, 15, 2.0));
    const auto turnAxes = batches(s, kTagTurnAxis);
    ASSERT_EQ(turnAxes.size(), 2u) << seq;  // turn 3's, and turn 1's as it now stands
    const auto along = [](const LineBatch* b) {
      return (b->vertices[1].position - b->vertices[0].position).normalized();
    };
    EXPECT_NEAR(std::abs(along(turnAxes[0]).dot(along(turnAxes[1]))), 1.0, 1e-5) << seq;
    EXPECT_TRUE(turnAxes[0]->vertices[0].color.head<3>().isApprox(kLockHighlight)) << seq;
    EXPECT_NE(labelContaining(s, "turn 3 on turn 1's axis"), nullptr) << seq;
  }
  AppState concealed = turnByTurn("ZYX", 40, 90, 15, 2.0);
  const labs::Lab& lab = labs::registry().of("gimbal");
  const Scene hidden =
      labs::gimbal_lab::GimbalView(concealed.section<GimbalState>(), labs::gimbal_lab::kTurnLock)
          .scene(lab.cameraFor(concealed, 16.0f / 9));
  EXPECT_EQ(labelContaining(hidden, "turn 3 on turn 1's axis"), nullptr);
  EXPECT_FALSE(
      batches(hidden, kTagTurnAxis)[0]->vertices[0].color.head<3>().isApprox(kLockHighlight));
  // Off lock the two axes are apart.
  const Scene offLock = sceneOf(turnByTurn("ZYX", 40, 60, 15, 2.0));
  const auto apart = batches(offLock, kTagTurnAxis);
  ASSERT_EQ(apart.size(), 2u);
  EXPECT_LT(
      std::abs(
          (apart[0]->vertices[1].position - apart[0]->vertices[0].position)
              .normalized()
              .dot((apart[1]->vertices[1].position - apart[1]->vertices[0].position).normalized())),
      0.9);
}

// Euler's theorem: the drawn axis is the eigenvector of R with eigenvalue 1, shown only
// when asked for and only for the whole rotation.
TEST(GimbalEulerAxis, TheAxisDrawnIsTheOneRLeavesInPlace) {
  for (const std::string& seq : kSequences) {
    AppState s = gimbal(seq, 20, 20, 70);
    EXPECT_TRUE(batches(sceneOf(s), scene::kTagEulerAxis).empty()) << seq;
    s.section<GimbalState>().eulerAxis = true;
    const Scene shown = sceneOf(s);
    const auto axis = batches(shown, scene::kTagEulerAxis);
    ASSERT_EQ(axis.size(), 1u) << seq;
    const Eigen::Vector3d a =
        (axis[0]->vertices[1].position - axis[0]->vertices[0].position).normalized().cast<double>();
    const Eigen::Matrix3d R = peer(seq, 20, 20, 70);
    EXPECT_LT((R * a - a).norm(), 1e-5) << seq;
    EXPECT_NE(labelContaining(shown, "Euler's axis"), nullptr);
    s.section<GimbalState>().turns = 1.0;
    EXPECT_TRUE(batches(sceneOf(s), scene::kTagEulerAxis).empty()) << seq;
  }
}

}  // namespace
}  // namespace gimbal::scene
