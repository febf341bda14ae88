// The parts the two-seater biplane is built of (models.cpp builds it, and its mount and gun,
// from them): its livery and palette, the cambered wings with their markings, the fuselage's
// stations, struts, propeller, wheels, fin and rudder. Aircraft frame: x forward (nose), y
// left, z up; the origin is the gunner mount's pivot.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include "scene/meshes.hpp"

namespace gimbal::scene::biplane {

inline constexpr float kPi = 3.14159265358979323846f;

// Height of the fuselage's top decking at the rear cockpit, below the mount's pivot.
inline constexpr float kDeckZ = -0.42f;
// The rotating gun ring sits on the decking, the pivot of the yoke this far above it.
inline constexpr float kRingZ = kDeckZ + 0.045f;
inline constexpr float kRingRadius = 0.36f;

struct Livery {
  Color upper, lower, cowling, strut, wire, tyre;
  bool roundels;  // RAF roundels and rudder stripes; otherwise black crosses on white
};

inline const Livery kFriendly{{0.36f, 0.34f, 0.20f},
                              {0.86f, 0.80f, 0.64f},
                              {0.52f, 0.54f, 0.56f},
                              {0.52f, 0.37f, 0.22f},
                              {0.15f, 0.15f, 0.16f},
                              {0.10f, 0.10f, 0.10f},
                              true};
inline const Livery kEnemy{{0.72f, 0.10f, 0.08f},
                           {0.62f, 0.70f, 0.78f},
                           {0.26f, 0.26f, 0.28f},
                           {0.30f, 0.22f, 0.16f},
                           {0.15f, 0.15f, 0.16f},
                           {0.10f, 0.10f, 0.10f},
                           false};
inline const Color kRoundelBlue{0.10f, 0.18f, 0.55f};
inline const Color kWhite{0.95f, 0.95f, 0.93f};
inline const Color kRoundelRed{0.78f, 0.10f, 0.10f};
inline const Color kBlack{0.05f, 0.05f, 0.05f};
inline const Color kLeather{0.36f, 0.22f, 0.12f};
inline const Color kSteel{0.46f, 0.47f, 0.50f};
inline const Color kGunMetal{0.24f, 0.25f, 0.27f};
inline const Color kWood{0.46f, 0.28f, 0.14f};

inline Eigen::Affine3f translation(float x, float y, float z) {
  return Eigen::Affine3f(Eigen::Translation3f(x, y, z));
}
inline Eigen::Affine3f rotation(float angle, const Eigen::Vector3f& axis) {
  return Eigen::Affine3f(Eigen::AngleAxisf(angle, axis));
}
// Turns a +z primitive to lie along +x or +y.
inline const Eigen::Affine3f kZtoX = rotation(kPi / 2, Eigen::Vector3f::UnitY());
inline const Eigen::Affine3f kZtoY = rotation(-kPi / 2, Eigen::Vector3f::UnitX());

inline std::shared_ptr<const Mesh> share(Mesh mesh) {
  return std::make_shared<const Mesh>(std::move(mesh));
}

// A wing (or tailplane) along y: a cambered NACA-style section with dihedral and rounded
// tips. The markings are laid on its surface with the same formulas.
struct Wing {
  float span, chord, leadingEdgeX, rootZ, dihedral, thickness, camber, tipRound;

  float chordScale(float y) const {
    const float s = (std::abs(y) - (span / 2 - tipRound)) / tipRound;
    return s <= 0 ? 1.0f : 0.2f + 0.8f * std::sqrt(std::max(0.0f, 1 - s * s));
  }
  float localChord(float y) const { return chord * chordScale(y); }
  float localLeadingEdge(float y) const {
    const float pivot = leadingEdgeX - 0.45f * chord;  // the tips round towards it
    return pivot + 0.45f * localChord(y);
  }
  float chordLineZ(float y) const { return rootZ + std::abs(y) * std::tan(dihedral); }
  // Camber line and half thickness at chord fraction u, in chords (NACA 4-digit forms).
  float camberAt(float u) const {
    constexpr float p = 0.4f;
    return u < p ? camber / (p * p) * (2 * p * u - u * u)
                 : camber / ((1 - p) * (1 - p)) * (1 - 2 * p + 2 * p * u - u * u);
  }
  float halfThickness(float u) const {
    return 5 * thickness *
           (0.2969f * std::sqrt(u) - 0.1260f * u - 0.3516f * u * u + 0.2843f * u * u * u -
            0.1015f * u * u * u * u);
  }
  float surfaceZ(float x, float y, bool upper) const {
    const float c = localChord(y);
    const float u = std::clamp((localLeadingEdge(y) - x) / c, 0.0f, 1.0f);
    return chordLineZ(y) + c * (camberAt(u) + (upper ? 1 : -1) * halfThickness(u));
  }
};

// The fuselage as stations (x, half width, bottom, top), heights from the rear decking.
struct Station {
  float x, halfWidth, bottom, top;
};
inline const std::vector<Station> kCowlingStations{
    {3.85f, 0.30f, -0.60f, 0.04f}, {3.5f, 0.40f, -0.80f, 0.11f}, {3.0f, 0.45f, -0.90f, 0.12f}};
inline const std::vector<Station> kFuselageStations{
    {3.0f, 0.45f, -0.90f, 0.12f},   {2.2f, 0.46f, -0.93f, 0.09f},   {1.3f, 0.45f, -0.88f, 0.03f},
    {0.4f, 0.43f, -0.80f, 0.0f},    {-0.6f, 0.38f, -0.68f, -0.01f}, {-1.8f, 0.29f, -0.50f, -0.03f},
    {-3.0f, 0.17f, -0.30f, -0.05f}, {-3.9f, 0.07f, -0.14f, -0.06f}, {-4.1f, 0.03f, -0.10f, -0.06f}};

// A flat decal lying on a surface: `lift` moves each point of the (u, v) plane onto it.
using Lift = std::function<Eigen::Vector3f(const Eigen::Vector3f&)>;

Mesh makeWing(const Wing& w, const Livery& livery);

// An annulus r0..r1 (r0 = 0 gives a disc) around `center` in the plane spanned by u, v,
// facing `normal`.
Mesh makeAnnulusDecal(const Eigen::Vector3f& center, const Eigen::Vector3f& u,
                      const Eigen::Vector3f& v, const Eigen::Vector3f& normal, float r0, float r1,
                      const Color& color, const Lift& lift);

// A rectangle ±halfU × ±halfV around `center`, subdivided so it can follow a curved
// surface.
Mesh makeRectDecal(const Eigen::Vector3f& center, const Eigen::Vector3f& u,
                   const Eigen::Vector3f& v, const Eigen::Vector3f& normal, float halfU,
                   float halfV, const Color& color, const Lift& lift);

// The national marking on a wing surface at (x, y): a roundel, or a cross on white.
void addWingMarking(MeshBuilder& b, const Wing& w, float x, float y, bool upper,
                    const Livery& livery);

Station fuselageAt(float x);

// A rounded-box section: a superellipse, boxy below and rounder on the top decking.
LoftSection fuselageSection(const Station& st, float scale, const Color& sides, const Color& belly);

Mesh loftStations(const std::vector<Station>& stations, const Color& sides, const Color& belly);

// An outline in the xz plane extruded ±thickness/2 along y.
Mesh makePlate(const std::vector<Eigen::Vector2f>& outline, float thickness, const Color& color);

void addStrut(MeshBuilder& b, const Eigen::Vector3f& from, const Eigen::Vector3f& to, float along,
              float across, const Color& color);

Mesh makePropeller();

Mesh makeWheel(const Livery& livery);

Mesh makeRudderStripes(const Livery& livery);

Mesh makeFin(const Livery& livery);

}  // namespace gimbal::scene::biplane
