#include "scene/models.hpp"

#include "scene/biplane_parts.hpp"

namespace gimbal::scene {

// In biplane's namespace, so that its names (its float kPi among them) are found here and
// in no other file of a unity batch.
namespace biplane {
namespace {

Mesh makeBiplane(const Livery& livery) {
  MeshBuilder b;
  b.add(loftStations(kCowlingStations, livery.cowling, livery.cowling));
  b.add(loftStations(kFuselageStations, livery.upper, livery.lower));
  {  // radiator face
    const Station& nose = kCowlingStations.front();
    Station front = nose;
    front.x += 0.02f;
    b.add(makeLoft({fuselageSection(nose, 0.85f, kBlack, kBlack),
                    fuselageSection(front, 0.85f, kBlack, kBlack)}));
  }
  b.add(makePropeller(),
        translation(3.97f, 0, kDeckZ - 0.25f) * rotation(0.45f, Eigen::Vector3f::UnitX()));
  // Exhaust pipes along both sides and the pilot's Vickers on the cowling.
  for (float side : {-1.0f, 1.0f}) {
    b.add(makeCylinder(0.035f, 2.3f, 10, {0.30f, 0.25f, 0.21f}),
          translation(1.0f, side * 0.50f, kDeckZ - 0.22f) * kZtoX);
  }
  b.add(makeCylinder(0.04f, 1.1f, 12, kGunMetal), translation(2.2f, 0.0f, kDeckZ + 0.17f) * kZtoX);

  const Wing upper{11.9f, 1.7f, 2.65f, kDeckZ + 0.85f, 0.055f, 0.07f, 0.04f, 0.7f};
  const Wing lower{11.4f, 1.7f, 2.35f, kDeckZ - 0.86f, 0.055f, 0.07f, 0.04f, 0.7f};
  b.add(makeWing(upper, livery));
  b.add(makeWing(lower, livery));
  for (float side : {-1.0f, 1.0f}) {
    const float y = side * 3.6f;  // between the struts of the outer bay
    addWingMarking(b, upper, upper.localLeadingEdge(y) - 0.5f * upper.chord, y, true, livery);
    addWingMarking(b, lower, lower.localLeadingEdge(y) - 0.5f * lower.chord, y, false, livery);
  }

  // Interplane struts (two bays a side), front and rear spars, and the bracing wires.
  auto spar = [](const Wing& w, float y, float fraction, bool top) {
    const float x = w.localLeadingEdge(y) - fraction * w.localChord(y);
    return Eigen::Vector3f(x, y, w.surfaceZ(x, y, top));
  };
  for (float side : {-1.0f, 1.0f}) {
    for (float fraction : {0.18f, 0.68f}) {
      std::vector<float> bays{side * 0.46f, side * 2.45f, side * 4.75f};
      for (std::size_t i = 1; i < bays.size(); ++i) {
        addStrut(b, spar(lower, bays[i], fraction, true), spar(upper, bays[i], fraction, false),
                 0.038f, 0.014f, livery.strut);
      }
      for (std::size_t i = 0; i + 1 < bays.size(); ++i) {
        addStrut(b, spar(lower, bays[i], fraction, true), spar(upper, bays[i + 1], fraction, false),
                 0.006f, 0.006f, livery.wire);
        addStrut(b, spar(upper, bays[i], fraction, false), spar(lower, bays[i + 1], fraction, true),
                 0.006f, 0.006f, livery.wire);
      }
      // Cabane struts from the top longerons up to the upper wing's centre section.
      const Eigen::Vector3f top = spar(upper, side * 0.5f, fraction, false);
      const Station st = fuselageAt(top.x());
      addStrut(b, {top.x(), side * 0.3f, kDeckZ + st.top - 0.03f}, top, 0.03f, 0.012f,
               livery.strut);
    }
  }

  // Tailplane, fin and rudder with its stripes, tail skid.
  b.add(makeWing({3.9f, 0.85f, -3.2f, kDeckZ - 0.1f, 0.0f, 0.08f, 0.0f, 0.5f}, livery));
  b.add(makeFin(livery));
  b.add(makeRudderStripes(livery));
  addStrut(b, {-3.7f, 0, kDeckZ - 0.12f}, {-3.5f, 0, kDeckZ - 0.45f}, 0.03f, 0.02f, livery.strut);

  // Landing gear: V struts to an axle with two wheels.
  constexpr float kAxleX = 2.3f, kAxleZ = kDeckZ - 1.45f, kWheelY = 0.95f;
  b.add(makeCylinder(0.03f, 2.1f, 10, kSteel), translation(kAxleX, -1.05f, kAxleZ) * kZtoY);
  for (float side : {-1.0f, 1.0f}) {
    for (float x : {2.8f, 1.75f}) {
      addStrut(b, {x, side * 0.3f, kDeckZ + fuselageAt(x).bottom + 0.05f},
               {kAxleX, side * 0.8f, kAxleZ}, 0.035f, 0.015f, livery.strut);
    }
    b.add(makeWheel(livery), translation(kAxleX, side * kWheelY, kAxleZ));
  }

  // Markings on the fuselage sides, turned to follow its taper.
  if (livery.roundels) {
    constexpr float kX = -1.7f;
    const Station st = fuselageAt(kX);
    const float taper = (fuselageAt(kX + 0.5f).halfWidth - fuselageAt(kX - 0.5f).halfWidth);
    for (float side : {-1.0f, 1.0f}) {
      const Eigen::Vector3f normal = Eigen::Vector3f(-taper, side, 0).normalized();  // outward, ⟂ u
      const Eigen::Vector3f u = Eigen::Vector3f(1, side * taper, 0).normalized();
      const Eigen::Vector3f v = Eigen::Vector3f::UnitZ();
      const float r = 0.2f;
      const Eigen::Vector3f center(kX, side * st.halfWidth, kDeckZ + (st.bottom + st.top) / 2);
      for (const auto& [radius, color, offset] :
           {std::tuple{r, kRoundelBlue, 0.012f}, std::tuple{r * 0.66f, kWhite, 0.016f},
            std::tuple{r * 0.32f, kRoundelRed, 0.02f}}) {
        const Eigen::Vector3f lifted = normal * offset;
        b.add(makeAnnulusDecal(
            center, u, v, normal, 0.0f, radius, color,
            [lifted](const Eigen::Vector3f& p) -> Eigen::Vector3f { return p + lifted; }));
      }
    }
  }

  // Cockpits: the pilot's, with a head, and the gunner's under the ring; the ring's fixed
  // track is part of the airframe.
  for (const auto& [x, radius] : {std::pair{1.3f, 0.3f}, std::pair{0.0f, kRingRadius - 0.02f}}) {
    const float deck = kDeckZ + fuselageAt(x).top;
    b.add(makeCylinder(radius, 0.02f, 32, kBlack), translation(x, 0, deck - 0.012f));
    b.add(makeTorus(radius, 0.03f, 40, 10, kLeather), translation(x, 0, deck + 0.01f));
  }
  b.add(makeSphere(0.12f, 20, 12, kLeather), translation(1.3f, 0, kDeckZ + 0.17f));
  b.add(makeTube(kRingRadius + 0.04f, kRingRadius - 0.03f, 0.02f, 48, kSteel),
        translation(0, 0, kRingZ - 0.035f));
  return b.take();
}

Mesh makeMountRing() {
  MeshBuilder b;
  b.add(makeTorus(kRingRadius, 0.03f, 48, 12, kSteel), translation(0, 0, kRingZ));
  // A red index on the ring's forward side shows how far it has turned.
  b.add(makeBox({0.08f, 0.05f, 0.05f}, kRoundelRed), translation(kRingRadius, 0, kRingZ + 0.02f));
  // The carriage across the ring, a post and the fork that holds the gun's trunnion.
  b.add(makeBox({0.06f, 2 * kRingRadius, 0.04f}, kGunMetal), translation(0, 0, kRingZ));
  b.add(makeCylinder(0.03f, -kRingZ - 0.2f, 12, kGunMetal), translation(0, 0, kRingZ));
  b.add(makeBox({0.06f, 0.26f, 0.04f}, kGunMetal), translation(0, 0, -0.2f));
  for (float side : {-1.0f, 1.0f}) {
    b.add(makeBox({0.05f, 0.025f, 0.22f}, kGunMetal), translation(0, side * 0.115f, -0.09f));
  }
  return b.take();
}

Mesh makeGun() {
  MeshBuilder b;
  const Color jacket{0.30f, 0.31f, 0.33f};
  b.add(makeBox({0.44f, 0.07f, 0.10f}, kGunMetal), translation(-0.14f, 0, 0));
  // The cooling jacket: a fat cylinder ringed by fins, then the muzzle and barrel.
  b.add(makeCylinder(0.05f, 0.64f, 20, jacket), translation(0.08f, 0, 0) * kZtoX);
  for (int i = 0; i < 10; ++i) {
    b.add(makeTube(0.06f, 0.045f, 0.014f, 20, kGunMetal),
          translation(0.12f + 0.06f * static_cast<float>(i), 0, 0) * kZtoX);
  }
  b.add(makeCylinder(0.032f, 0.06f, 16, kGunMetal), translation(0.72f, 0, 0) * kZtoX);
  b.add(makeCylinder(0.013f, kGunMuzzle / kGunScale - 0.78f, 10, kGunMetal),
        translation(0.78f, 0, 0) * kZtoX);
  // The drum magazine on top, with its centre boss.
  b.add(makeCylinder(0.13f, 0.045f, 32, {0.22f, 0.23f, 0.22f}), translation(-0.12f, 0, 0.05f));
  b.add(makeCylinder(0.035f, 0.065f, 16, kGunMetal), translation(-0.12f, 0, 0.05f));
  // Spade grip at the back and the trunnion pin through the fork.
  b.add(makeBox({0.03f, 0.03f, 0.14f}, kGunMetal), translation(-0.39f, 0, -0.05f));
  b.add(makeBox({0.03f, 0.16f, 0.03f}, kWood), translation(-0.39f, 0, -0.12f));
  b.add(makeCylinder(0.02f, 0.26f, 12, kSteel), translation(0, -0.13f, 0) * kZtoY);
  MeshBuilder scaled;
  scaled.add(b.take(), Eigen::Affine3f(Eigen::Scaling(kGunScale)));
  return scaled.take();
}

// Re-centres a mesh on its bounds and scales it.
Mesh centredScaled(const Mesh& mesh, float scale) {
  MeshBuilder b;
  b.add(mesh, Eigen::Affine3f(Eigen::Scaling(scale)) *
                  Eigen::Affine3f(Eigen::Translation3f(-boundsCenter(mesh))));
  return b.take();
}

Models buildModels() {
  Models m;
  const Mesh biplane = makeBiplane(kFriendly);
  const Mesh ring = makeMountRing();
  const Mesh gun = makeGun();
  m.biplane = share(biplane);
  m.mountRing = share(ring);
  m.gun = share(gun);
  m.enemy = share(centredScaled(makeBiplane(kEnemy), 0.45f));
  {
    MeshBuilder whole;
    whole.add(biplane);
    whole.add(ring);
    whole.add(gun, rotation(kPi, Eigen::Vector3f::UnitZ()) *
                       rotation(-0.4f, Eigen::Vector3f::UnitY()));  // aft, raised
    m.gimbalAircraft = share(centredScaled(whole.mesh(), 0.28f));
  }
  for (std::size_t ring = 0; ring < 3; ++ring) {
    const float r = kGimbalRingRadius[ring];
    const float reach = ring == 0 ? r + 0.45f : kGimbalRingRadius[ring - 1];
    for (std::size_t colour = 0; colour < 4; ++colour) {
      const Color c =
          colour < 3 ? ringColor(static_cast<int>(ring), static_cast<int>(colour)) : kLockHighlight;
      if (colour < 3) m.gimbalRings[ring][colour] = share(makeTorus(r, 0.07f, 96, 16, c));
      const Mesh pin = makeCylinder(0.05f, reach - r + 0.1f, 16, c);
      MeshBuilder pins;
      pins.add(pin, translation(0, 0, r - 0.05f));
      pins.add(pin, rotation(kPi, Eigen::Vector3f::UnitX()) * translation(0, 0, r - 0.05f));
      m.gimbalPins[ring][colour] = share(pins.take());
    }
  }
  m.marker = share(makeSphere(0.3f, 20, 12, {1.0f, 0.85f, 0.1f}));
  return m;
}

}  // namespace
}  // namespace biplane

Color axisColor(int axis) {
  // Red, green and blue as the convention has them, the red darker and the green lighter
  // than the pure hues, so that with a red–green deficiency they still differ in lightness
  // (tests/scene/palette_test.cpp).
  static const std::array<Color, 3> colors{Color{0.85f, 0.30f, 0.30f}, Color{0.20f, 0.85f, 0.20f},
                                           Color{0.18f, 0.38f, 0.95f}};
  return colors[static_cast<std::size_t>(axis)];
}

Color ringColor(int ring, int axis) {
  // The inner ring lighter, enough that it stays apart from an outer ring about the same
  // axis (Z-X-Z) for tritanopes too.
  return ring == 2 ? Color(0.4f * axisColor(axis) + Color::Constant(0.6f)) : axisColor(axis);
}

const Models& models() {
  static const Models instance = biplane::buildModels();
  return instance;
}

}  // namespace gimbal::scene
