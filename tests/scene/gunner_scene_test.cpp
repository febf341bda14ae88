#include "labs/gunner/gunner_scene.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/euler.hpp"
#include "core/mount.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "render/camera.hpp"
#include "scene/models.hpp"
#include "scene_queries.hpp"

namespace gimbal::scene {
namespace {

using namespace labs::gunner;
using testing::batches;
using testing::instancesOf;
using testing::labelContaining;
using testing::sceneOf;

AppState gunner(double azimuthDeg, double elevationDeg) {
  AppState s;
  s.lab = "gunner";
  s.section<GunnerState>().azimuthDeg = azimuthDeg;
  s.section<GunnerState>().elevationDeg = elevationDeg;
  return s;
}

// docs/math.md §2 written out here, independently of core: d = (cos e cos a, cos e sin a, sin e).
Eigen::Vector3f expectedSight(double azimuthDeg, double elevationDeg) {
  const double a = azimuthDeg * kPi / 180, e = elevationDeg * kPi / 180;
  return Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e))
      .cast<float>();
}

const std::vector<std::pair<double, double>> kAims{{30, 25},  {30, 80}, {30, 90}, {-120, 10},
                                                   {175, 45}, {0, 0},   {270, 60}};

TEST(GunnerScene, LineOfSightRunsFromTheGunAlongTheCoresDirection) {
  for (const auto& [az, el] : kAims) {
    const Scene s = sceneOf(gunner(az, el));
    const auto found = batches(s, kTagLineOfSight);
    ASSERT_EQ(found.size(), 1u);
    const auto& v = found[0]->vertices;
    ASSERT_EQ(v.size(), 2u);
    // From the muzzle out to the sky sphere, on the line through the pivot.
    const Eigen::Vector3f direction = (v[1].position - v[0].position);
    EXPECT_NEAR((v[0].position - kMountPosition).norm(), kGunMuzzle, 1e-4f);
    EXPECT_NEAR((v[1].position - kMountPosition).norm(), kSkyRadius, 1e-4f);
    EXPECT_NEAR((v[0].position - kMountPosition).normalized().dot(direction.normalized()), 1.0f,
                1e-5f);
    const Eigen::Vector3f core =
        GunnerMount{az * kPi / 180, el * kPi / 180}.lineOfSight().cast<float>();
    EXPECT_TRUE(direction.normalized().isApprox(core, 1e-5f)) << az << " " << el;
    EXPECT_TRUE(direction.normalized().isApprox(expectedSight(az, el), 1e-5f)) << az << " " << el;
    EXPECT_FALSE(found[0]->depthTested);  // drawn on top
  }
}

TEST(GunnerScene, GunBarrelPointsAlongTheLineOfSightAndTheRingStaysLevel) {
  const Models& m = models();
  for (const auto& [az, el] : kAims) {
    const Scene s = sceneOf(gunner(az, el));
    const auto gun = instancesOf(s, m.gun.get());
    const auto ring = instancesOf(s, m.mountRing.get());
    ASSERT_EQ(gun.size(), 1u);
    ASSERT_EQ(ring.size(), 1u);
    const Eigen::Matrix3f G = gun[0]->model.topLeftCorner<3, 3>();
    const Eigen::Matrix3f Q = ring[0]->model.topLeftCorner<3, 3>();
    // Both are rotations placed at the pivot.
    EXPECT_TRUE((G.transpose() * G).isIdentity(1e-5f));
    EXPECT_NEAR(G.determinant(), 1.0f, 1e-5f);
    EXPECT_TRUE((Q.transpose() * Q).isIdentity(1e-5f));
    EXPECT_NEAR(Q.determinant(), 1.0f, 1e-5f);
    EXPECT_TRUE(Eigen::Vector3f(gun[0]->model.topRightCorner<3, 1>()).isApprox(kMountPosition));
    // The barrel (model +x) is the line of sight; the ring turns about the vertical only,
    // by the azimuth; the gun's trunnion (y) is the ring's.
    EXPECT_TRUE(G.col(0).isApprox(expectedSight(az, el), 1e-5f)) << az << " " << el;
    EXPECT_TRUE(Q.col(2).isApprox(Eigen::Vector3f::UnitZ(), 1e-5f));
    EXPECT_TRUE(G.col(1).isApprox(Q.col(1), 1e-5f));
    const double a = az * kPi / 180;
    EXPECT_TRUE(Q.col(0).isApprox(Eigen::Vector3f(std::cos(a), std::sin(a), 0), 1e-5f))
        << az << " " << el;
  }
}

TEST(GunnerScene, ElevationAxisIsHorizontalAndTurnsWithTheRing) {
  for (const auto& [az, el] : kAims) {
    const Scene s = sceneOf(gunner(az, el));
    const auto found = batches(s, kTagElevationAxis);
    ASSERT_EQ(found.size(), 1u);
    const Eigen::Vector3f axis =
        (found[0]->vertices[1].position - found[0]->vertices[0].position).normalized();
    const double a = az * kPi / 180;
    EXPECT_NEAR(axis.z(), 0.0f, 1e-6f);
    EXPECT_NEAR(std::abs(axis.dot(Eigen::Vector3f(-std::sin(a), std::cos(a), 0))), 1.0f, 1e-5f);
    const auto vertical = batches(s, kTagAzimuthAxis);
    ASSERT_EQ(vertical.size(), 1u);
    const Eigen::Vector3f up =
        (vertical[0]->vertices[1].position - vertical[0]->vertices[0].position).normalized();
    EXPECT_TRUE(up.isApprox(Eigen::Vector3f::UnitZ()));
  }
}

// Half-extents of the ellipse about the aim point along the azimuth direction
// (−sin a, cos a, 0) and along the elevation direction, and its largest offset out of the
// sky's tangent plane.
struct Extent {
  float azimuth = 0, elevation = 0, outOfPlane = 0;
};
Extent ellipseExtent(double azimuthDeg, double elevationDeg) {
  const Scene s = sceneOf(gunner(azimuthDeg, elevationDeg));
  const auto found = batches(s, kTagVelocityEllipse);
  EXPECT_EQ(found.size(), 1u);
  const double a = azimuthDeg * kPi / 180, e = elevationDeg * kPi / 180;
  const Eigen::Vector3f d = expectedSight(azimuthDeg, elevationDeg);
  const Eigen::Vector3f aim = kMountPosition + kSkyRadius * d;
  const Eigen::Vector3f across(-std::sin(a), std::cos(a), 0);
  const Eigen::Vector3f up =
      Eigen::Vector3d(-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e))
          .cast<float>();
  Extent x;
  for (const LineVertex& v : found[0]->vertices) {
    const Eigen::Vector3f r = v.position - aim;
    x.azimuth = std::max(x.azimuth, std::abs(r.dot(across)));
    x.elevation = std::max(x.elevation, std::abs(r.dot(up)));
    x.outOfPlane = std::max(x.outOfPlane, std::abs(r.dot(d)));
  }
  return x;
}

TEST(GunnerScene, VelocityEllipseShrinksAcrossWithCosElevationAndCollapsesAtTheZenith) {
  // Semi-axes 1 (elevation) and cos e (azimuth), docs/math.md §2, times the drawing scale.
  for (double el : {0.0, 25.0, 45.0, 80.0, 89.0}) {
    const Extent x = ellipseExtent(30, el);
    EXPECT_NEAR(x.elevation, kEllipseScale, 1e-3f) << el;
    EXPECT_NEAR(x.azimuth, kEllipseScale * std::cos(el * kPi / 180), 1e-3f) << el;
    EXPECT_LT(x.outOfPlane, 1e-4f) << el;
  }
  EXPECT_GT(ellipseExtent(30, 25).azimuth, ellipseExtent(30, 80).azimuth);
  const Extent zenith = ellipseExtent(30, 90);
  EXPECT_LT(zenith.azimuth, 1e-5f);  // a line: the lost direction
  EXPECT_NEAR(zenith.elevation, kEllipseScale, 1e-3f);
}

TEST(GunnerScene, SkyGridConvergesAtTheZenithOfTheHemisphere) {
  const Scene s = sceneOf(gunner(30, 25));
  const auto grid = batches(s, kTagSkyGrid);
  ASSERT_EQ(grid.size(), 1u);
  const Eigen::Vector3f zenith = kMountPosition + kSkyRadius * Eigen::Vector3f::UnitZ();
  int atZenith = 0;
  for (const LineVertex& v : grid[0]->vertices) {
    const Eigen::Vector3f r = v.position - kMountPosition;
    EXPECT_NEAR(r.norm(), kSkyRadius, 1e-3f);
    EXPECT_GT(r.z(), -1e-4f);  // the upper hemisphere only
    if ((v.position - zenith).norm() < 1e-3f) ++atZenith;
  }
  EXPECT_GE(atZenith, 8);  // the meridians meet there
}

TEST(GunnerScene, TargetPlaneFliesAlongItsAzimuthAndElevation) {
  AppState s = gunner(30, 25);
  s.section<GunnerState>().target.azimuthDeg = 100;
  s.section<GunnerState>().target.elevationDeg = 40;
  const Scene withTarget = sceneOf(s);
  const auto enemy = instancesOf(withTarget, models().enemy.get());
  ASSERT_EQ(enemy.size(), 1u);
  const Eigen::Vector3f where = enemy[0]->model.topRightCorner<3, 1>();
  EXPECT_TRUE(((where - kMountPosition).normalized()).isApprox(expectedSight(100, 40), 1e-5f));
  EXPECT_NE(labelContaining(withTarget, "target"), nullptr);

  s.section<GunnerState>().target.show = false;
  EXPECT_TRUE(instancesOf(sceneOf(s), models().enemy.get()).empty());
}

TEST(GunnerScene, DuringAPassTheTargetSaysHowWellTheGunHoldsIt) {
  const GunnerState s = gunner(30, 25).section<GunnerState>();
  const scene::Camera camera = autoCamera(s, 16.0f / 9);
  EXPECT_NE(labelContaining(buildScene(s, camera, AimFeedback{0.4, false}), "on target"), nullptr);
  EXPECT_NE(labelContaining(buildScene(s, camera, AimFeedback{2.34, false}), "off by 2.3°"),
            nullptr);
  EXPECT_NE(labelContaining(buildScene(s, camera, AimFeedback{7.2, true}), "LOST: off by 7°"),
            nullptr);
  EXPECT_EQ(labelContaining(buildScene(s, camera), "on target"), nullptr);
}

TEST(GunnerScene, LabelsNameTheAxesAndTheCameraFollowsTheFlag) {
  AppState s = gunner(30, 25);
  const Scene automatic = sceneOf(s);
  for (const char* text : {"azimuth axis", "elevation axis", "line of sight"}) {
    EXPECT_NE(labelContaining(automatic, text), nullptr) << text;
  }
  EXPECT_TRUE(automatic.camera.eye.isApprox(
      labs::gunner::autoCamera(s.section<GunnerState>(), 16.0f / 9).eye));
  // The auto camera sees the pivot and the zenith in front of it.
  const Eigen::Vector3f forward = (automatic.camera.target - automatic.camera.eye).normalized();
  for (const Eigen::Vector3f& p :
       {kMountPosition, Eigen::Vector3f(kMountPosition + kSkyRadius * Eigen::Vector3f::UnitZ())}) {
    const Eigen::Vector3f toPoint = (p - automatic.camera.eye).normalized();
    EXPECT_GT(toPoint.dot(forward), std::cos(automatic.camera.fovYDegrees / 2 * kPi / 180));
  }

  s.camera = Camera{};
  s.camera->eye = {1, 2, 3};
  EXPECT_TRUE(sceneOf(s).camera.eye.isApprox(Eigen::Vector3f(1, 2, 3)));
}

// The projected box of `points` through `camera` in a viewport of `aspect` (its height 1).
Eigen::AlignedBox2f projected(const Camera& camera, const std::vector<Eigen::Vector3f>& points,
                              float aspect) {
  Eigen::AlignedBox2f box;
  for (const Eigen::Vector3f& p : points) {
    Eigen::Vector2f pixel;
    EXPECT_TRUE(render::projectToPixel(camera, p, 1000, static_cast<int>(1000 / aspect), pixel));
    box.extend(pixel / (1000 / aspect));
  }
  return box;
}

std::vector<Eigen::Vector3f> worldVertices(const MeshInstance& m) {
  std::vector<Eigen::Vector3f> out;
  for (const Vertex& v : m.mesh->vertices) {
    out.push_back((m.model * v.position.homogeneous()).head<3>());
  }
  return out;
}

TEST(GunnerScene, TheAutoCameraShowsTheWholeSubjectAndTheGunLargeAtEveryAspect) {
  // The scene's share of the window beside the sidebar: 1024×768, 1280×720, 1920×1080. The
  // whole aircraft, the aim point with its ellipse and the target must fit, which leaves
  // the gun (drawn 2.5 times life size) at least 11% of the height in a landscape view and
  // 9% in the narrow one.
  for (const auto& [aspect, gunShare] :
       {std::pair{594.0f / 768.0f, 0.09f}, {780.0f / 720.0f, 0.11f}, {1420.0f / 1080.0f, 0.11f}}) {
    for (const auto& [az, el] : kAims) {
      AppState s = gunner(az, el);
      s.section<GunnerState>().target.azimuthDeg = az + 10;
      s.section<GunnerState>().target.elevationDeg = std::min(el + 5, 90.0);
      const Camera camera = labs::registry().of("gunner").cameraFor(s, aspect);
      const Scene scene = labs::registry().of("gunner").view(s)->scene(camera);
      std::vector<Eigen::Vector3f> everything;
      for (const MeshInstance& m : scene.meshes) {
        const std::vector<Eigen::Vector3f> v = worldVertices(m);
        everything.insert(everything.end(), v.begin(), v.end());
      }
      const Eigen::AlignedBox2f all = projected(camera, everything, aspect);
      EXPECT_GE(all.min().minCoeff(), 0.0f) << aspect << " " << az << " " << el;
      EXPECT_LE(all.max().x(), aspect) << aspect << " " << az << " " << el;
      EXPECT_LE(all.max().y(), 1.0f) << aspect << " " << az << " " << el;
      const auto gun = instancesOf(scene, models().gun.get());
      ASSERT_EQ(gun.size(), 1u);
      const Eigen::AlignedBox2f g = projected(camera, worldVertices(*gun[0]), aspect);
      const float length = g.sizes().maxCoeff();
      EXPECT_GE(length, gunShare) << aspect << " " << az << " " << el;
    }
  }
}

TEST(GunnerScene, TheAutoCameraHoldsStillWhileTheElevationChangesAndFollowsTheAzimuth) {
  // A sweep or a dragged elevation moves the gun and nothing else: the view is the same at
  // every elevation from the horizon up (the renderer then keeps the sky and the aircraft).
  for (const double az : {0.0, 135.0, 250.0}) {
    const Camera level = autoCamera(gunner(az, 0).section<GunnerState>(), 16.0f / 9);
    for (const double el : {10.0, 25.0, 80.0, 89.0, 90.0}) {
      const Camera raised = autoCamera(gunner(az, el).section<GunnerState>(), 16.0f / 9);
      EXPECT_EQ(raised.eye, level.eye) << az << " " << el;
      EXPECT_EQ(raised.target, level.target) << az << " " << el;
    }
    // Below the horizon the arc reaches down to the gun's elevation, so the aim point stays
    // in view.
    const Camera lowered = autoCamera(gunner(az, -40).section<GunnerState>(), 16.0f / 9);
    EXPECT_FALSE(lowered.eye.isApprox(level.eye)) << az;
  }
  // The camera stands behind the gun's side: it turns with the azimuth.
  EXPECT_FALSE(
      autoCamera(gunner(135, 25).section<GunnerState>(), 16.0f / 9)
          .eye.isApprox(autoCamera(gunner(200, 25).section<GunnerState>(), 16.0f / 9).eye));
}

}  // namespace
}  // namespace gimbal::scene
