#include "scene/spacecraft.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "core/euler.hpp"
#include "scene/meshes.hpp"

namespace gimbal::scene {

namespace {

constexpr float kPiF = static_cast<float>(kPi);

// The two solar panels differ (the +y one lighter in the livery, darker on a ghost), so that
// a half turn about the nose shows: the craft is otherwise nearly symmetric about it.
struct Palette {
  Color foil, panel, plusYPanel, boom, dish, tracker;
};

const Palette kLivery{{0.85f, 0.66f, 0.25f}, {0.12f, 0.20f, 0.50f}, {0.30f, 0.48f, 0.95f},
                      {0.60f, 0.62f, 0.65f}, {0.92f, 0.92f, 0.90f}, {0.15f, 0.15f, 0.17f}};

Palette flat(const Color& c) { return {c, c, 0.45f * c, c, c, c}; }

Eigen::Affine3f at(const Eigen::Vector3f& offset) {
  return Eigen::Affine3f(Eigen::Translation3f(offset));
}

// A +z primitive turned to lie along +x or along ±y.
Eigen::Affine3f alongX(const Eigen::Vector3f& from) {
  return at(from) * Eigen::AngleAxisf(kPiF / 2, Eigen::Vector3f::UnitY());
}
Eigen::Affine3f alongY(const Eigen::Vector3f& from, float sign) {
  return at(from) * Eigen::AngleAxisf(-sign * kPiF / 2, Eigen::Vector3f::UnitX());
}

// A ring of `radius` around the x axis at `x`, for the dish's loft.
LoftSection ringAt(float x, float radius, const Color& color) {
  constexpr int kPoints = 32;
  LoftSection ring;
  for (int i = 0; i < kPoints; ++i) {
    const float a = 2 * kPiF * static_cast<float>(i) / kPoints;
    ring.push_back({{x, radius * std::cos(a), radius * std::sin(a)}, color});
  }
  return ring;
}

Mesh buildSpacecraft(const Palette& p) {
  MeshBuilder b;
  b.add(makeBox({1.2f, 1.0f, 1.0f}, p.foil));
  for (float side : {-1.0f, 1.0f}) {
    b.add(makeCylinder(0.04f, 0.4f, 12, p.boom), alongY({0, side * 0.5f, 0}, side));
    b.add(makeBox({0.9f, 1.9f, 0.04f}, side > 0 ? p.plusYPanel : p.panel),
          at({0, side * 1.85f, 0}));
  }
  b.add(makeCylinder(0.06f, 0.3f, 16, p.boom), alongX({0.6f, 0, 0}));
  b.add(makeLoft({ringAt(0.85f, 0.1f, p.dish), ringAt(1.1f, 0.6f, p.dish)}));
  b.add(makeCylinder(0.025f, kNoseTip.x() - 1.1f, 8, p.boom), alongX({1.1f, 0, 0}));
  b.add(makeCylinder(0.12f, 0.25f, 16, p.tracker), at({-0.25f, 0.2f, 0.5f}));
  return b.take();
}

}  // namespace

const SpacecraftModels& spacecraftModels() {
  static const SpacecraftModels models{std::make_shared<const Mesh>(buildSpacecraft(kLivery)),
                                       flatSpacecraft(kDesiredGhostColor),
                                       flatSpacecraft(kOtherGhostColor)};
  return models;
}

Material foilMaterial() {
  Material foil;
  foil.specular = 0.5f;
  foil.shininess = 24.0f;
  return foil;
}

Material ghostMaterial() {
  Material ghost;
  ghost.specular = 0.0f;
  ghost.emissive = 0.5f;
  ghost.opacity = 0.4f;
  return ghost;
}

void setSpaceSky(Environment& environment) {
  environment.skyZenith = {0.02f, 0.03f, 0.08f};
  environment.skyHorizon = {0.07f, 0.08f, 0.15f};
  environment.drawGround = false;
}

std::shared_ptr<const Mesh> flatSpacecraft(const Eigen::Vector3f& color) {
  return std::make_shared<const Mesh>(buildSpacecraft(flat(color)));
}

}  // namespace gimbal::scene
