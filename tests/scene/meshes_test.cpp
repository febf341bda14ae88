#include "scene/meshes.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <utility>

#include "mesh_checks.hpp"

namespace gimbal::scene {
namespace {

using testing::isClosed;
using testing::isWellFormed;
using testing::windingMatchesNormals;

constexpr double kPi = 3.14159265358979323846;
const Color kGrey{0.5f, 0.5f, 0.5f};

void expectSolid(const Mesh& m) {
  EXPECT_TRUE(isWellFormed(m));
  EXPECT_TRUE(isClosed(m));
  EXPECT_TRUE(windingMatchesNormals(m));
}

TEST(Meshes, BoxIsClosedOutwardAndHasItsVolume) {
  const Mesh box = makeBox({2.0f, 3.0f, 0.5f}, kGrey);
  expectSolid(box);
  EXPECT_EQ(box.vertices.size(), 24u);
  EXPECT_NEAR(signedVolume(box), 2.0 * 3.0 * 0.5, 1e-6);
  for (const Vertex& v : box.vertices) {
    // The normal is the face's axis, and the vertex lies on that side of the centre.
    EXPECT_FLOAT_EQ(v.normal.cwiseAbs().maxCoeff(), 1.0f);
    EXPECT_GT(v.normal.dot(v.position), 0.0f);
  }
}

TEST(Meshes, SphereNormalsAreRadialAndVolumeApproachesFourThirdsPiR3) {
  const float r = 1.5f;
  const Mesh sphere = makeSphere(r, 48, 24, kGrey);
  expectSolid(sphere);
  for (const Vertex& v : sphere.vertices) {
    EXPECT_NEAR(v.position.norm(), r, 1e-5f);
    EXPECT_GT(v.normal.dot(v.position.normalized()), 0.9999f);
  }
  // An inscribed polyhedron: a little less than the sphere, within 1 %.
  const double exact = 4.0 / 3.0 * kPi * r * r * r;
  EXPECT_LT(signedVolume(sphere), exact);
  EXPECT_GT(signedVolume(sphere), 0.99 * exact);
}

TEST(Meshes, TorusNormalsPointAwayFromTheCentreCircle) {
  const float R = 2.0f, r = 0.3f;
  const Mesh torus = makeTorus(R, r, 64, 16, kGrey);
  expectSolid(torus);
  for (const Vertex& v : torus.vertices) {
    const Eigen::Vector3f planar(v.position.x(), v.position.y(), 0.0f);
    const Eigen::Vector3f fromCircle = v.position - R * planar.normalized();
    EXPECT_NEAR(fromCircle.norm(), r, 1e-5f);
    EXPECT_GT(v.normal.dot(fromCircle.normalized()), 0.9999f);
  }
  const double exact = 2.0 * kPi * kPi * R * r * r;  // Pappus
  EXPECT_NEAR(signedVolume(torus), exact, 0.03 * exact);
}

TEST(Meshes, CylinderAndTubeAreClosedWithTheirVolumes) {
  const Mesh cylinder = makeCylinder(0.5f, 2.0f, 64, kGrey);
  expectSolid(cylinder);
  EXPECT_NEAR(signedVolume(cylinder), kPi * 0.25 * 2.0, 0.01 * kPi * 0.25 * 2.0);

  const Mesh tube = makeTube(1.0f, 0.6f, 0.5f, 64, kGrey);
  expectSolid(tube);
  const double annulus = kPi * (1.0 - 0.36) * 0.5;
  EXPECT_NEAR(signedVolume(tube), annulus, 0.01 * annulus);
  for (const Vertex& v : tube.vertices) {
    // Walls face away from the material: outward at r = 1, towards the axis at r = 0.6.
    const float radius = std::hypot(v.position.x(), v.position.y());
    const Eigen::Vector3f radial(v.position.x() / radius, v.position.y() / radius, 0.0f);
    if (std::abs(v.normal.z()) < 0.5f) {
      EXPECT_NEAR(v.normal.dot(radial), radius > 0.8f ? 1.0f : -1.0f, 1e-5f);
    }
  }
}

// Square rings along +x, listed either way round.
std::vector<LoftSection> squareLoft(bool counterClockwise) {
  std::vector<LoftSection> sections;
  for (float x : {0.0f, 1.0f, 3.0f}) {
    LoftSection ring;
    constexpr std::array<std::pair<float, float>, 4> corners{
        {{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}};
    for (const auto& [y, z] : corners) {
      ring.push_back({{x, y, counterClockwise ? z : -z}, kGrey});
    }
    sections.push_back(ring);
  }
  return sections;
}

TEST(Meshes, LoftFacesOutwardWhicheverWayTheRingsRun) {
  for (bool ccw : {true, false}) {
    const Mesh loft = makeLoft(squareLoft(ccw));
    expectSolid(loft);
    EXPECT_NEAR(signedVolume(loft), 2.0 * 2.0 * 3.0, 1e-5) << "ccw " << ccw;
  }
}

TEST(Meshes, TaperedLoftHasTheFrustumVolume) {
  // Circles shrinking from radius 1 to 0.5 over length 2: a frustum, π h (R² + Rr + r²)/3.
  std::vector<LoftSection> sections;
  for (int k = 0; k <= 8; ++k) {
    const float z = 0.25f * static_cast<float>(k), r = 1.0f - 0.5f * z / 2.0f;
    LoftSection ring;
    for (int i = 0; i < 96; ++i) {
      const float t = static_cast<float>(2 * kPi) * static_cast<float>(i) / 96;
      ring.push_back({{r * std::cos(t), r * std::sin(t), z}, kGrey});
    }
    sections.push_back(ring);
  }
  const Mesh loft = makeLoft(sections);
  expectSolid(loft);
  const double frustum = kPi * 2.0 * (1.0 + 0.5 + 0.25) / 3.0;
  EXPECT_NEAR(signedVolume(loft), frustum, 0.005 * frustum);
}

TEST(Meshes, BuilderKeepsFacesOutwardUnderMirrorsAndStretches) {
  MeshBuilder builder;
  const Mesh box = makeBox({1.0f, 1.0f, 1.0f}, kGrey);
  builder.add(box, Eigen::Affine3f(Eigen::Translation3f(5, 0, 0)) *
                       Eigen::Affine3f(Eigen::Scaling(-1.0f, 1.0f, 1.0f)));
  builder.add(makeCylinder(1.0f, 1.0f, 48, kGrey),
              Eigen::Affine3f(Eigen::Scaling(3.0f, 0.5f, 2.0f)));
  const Mesh& m = builder.mesh();
  expectSolid(m);
  EXPECT_NEAR(signedVolume(m), 1.0 + kPi * 3.0 * 0.5 * 2.0, 0.02 * kPi * 3.0);
  // On the stretched (elliptic) cylinder's wall, normals are ∝ (x/a², y/b²), not radial.
  for (std::size_t i = box.vertices.size(); i < m.vertices.size(); ++i) {
    const Vertex& v = m.vertices[i];
    if (std::abs(v.normal.z()) > 0.5f) continue;
    const Eigen::Vector3f expected =
        Eigen::Vector3f(v.position.x() / 9.0f, v.position.y() / 0.25f, 0.0f).normalized();
    EXPECT_GT(v.normal.dot(expected), 0.99f);
  }
}

TEST(Meshes, SegmentTransformSpansTheSegment) {
  const Eigen::Vector3f from(1, 2, 3), to(2, 4, 7);
  const Eigen::Affine3f t = segmentTransform(from, to, 0.1f, 0.05f, Eigen::Vector3f::UnitX());
  EXPECT_TRUE((t * Eigen::Vector3f(0, 0, 0)).isApprox(from));
  EXPECT_TRUE((t * Eigen::Vector3f(0, 0, 1)).isApprox(to));
  EXPECT_NEAR(t.linear().col(0).norm(), 0.1f, 1e-6f);
  EXPECT_NEAR(t.linear().col(1).norm(), 0.05f, 1e-6f);
  EXPECT_NEAR(t.linear().col(0).dot(to - from), 0.0f, 1e-5f);
  EXPECT_GT(t.linear().determinant(), 0.0f);
}

}  // namespace
}  // namespace gimbal::scene
