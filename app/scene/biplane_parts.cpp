#include "scene/biplane_parts.hpp"

#include <tuple>

namespace gimbal::scene::biplane {

Mesh makeWing(const Wing& w, const Livery& livery) {
  std::vector<float> stations;
  const float half = w.span / 2, tipStart = half - w.tipRound;
  for (float s : {1.0f, 0.97f, 0.88f, 0.7f, 0.4f}) stations.push_back(-(tipStart + s * w.tipRound));
  constexpr float kSpanwiseStep = 0.9f;  // metres between sections inboard of the tips
  const int inner = static_cast<int>(std::ceil(tipStart / kSpanwiseStep));
  for (int i = -inner; i <= inner; ++i)
    stations.push_back(tipStart * static_cast<float>(i) / inner);
  for (float s : {0.4f, 0.7f, 0.88f, 0.97f, 1.0f}) stations.push_back(tipStart + s * w.tipRound);

  constexpr int kChordPoints = 14;
  std::vector<LoftSection> sections;
  for (float y : stations) {
    const float c = w.localChord(y), le = w.localLeadingEdge(y), z0 = w.chordLineZ(y);
    LoftSection ring;
    auto point = [&](int i, bool upper) {
      const float u = 0.5f * (1 - std::cos(kPi * static_cast<float>(i) / kChordPoints));
      const float z = w.camberAt(u) + (upper ? 1 : -1) * w.halfThickness(u);
      ring.push_back({{le - u * c, y, z0 + z * c}, upper ? livery.upper : livery.lower});
    };
    for (int i = kChordPoints; i >= 0; --i) point(i, true);
    for (int i = 1; i <= kChordPoints; ++i) point(i, false);
    sections.push_back(std::move(ring));
  }
  return makeLoft(sections);
}

Mesh makeAnnulusDecal(const Eigen::Vector3f& center, const Eigen::Vector3f& u,
                      const Eigen::Vector3f& v, const Eigen::Vector3f& normal, float r0, float r1,
                      const Color& color, const Lift& lift) {
  constexpr int kSegments = 48, kRadial = 3;
  Mesh m;
  for (int k = 0; k <= kRadial; ++k) {
    const float r = r0 + (r1 - r0) * static_cast<float>(k) / kRadial;
    for (int i = 0; i < kSegments; ++i) {
      const float t = 2 * kPi * static_cast<float>(i) / kSegments;
      m.vertices.push_back({lift(center + r * (std::cos(t) * u + std::sin(t) * v)), normal, color});
    }
  }
  const bool ccw = u.cross(v).dot(normal) > 0;
  for (std::uint32_t k = 0; k < kRadial; ++k) {
    for (std::uint32_t i = 0; i < kSegments; ++i) {
      const std::uint32_t a = k * kSegments + i, b = k * kSegments + (i + 1) % kSegments;
      const std::uint32_t c = b + kSegments, d = a + kSegments;
      if (ccw) {
        m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
      } else {
        m.indices.insert(m.indices.end(), {a, c, b, a, d, c});
      }
    }
  }
  return m;
}

Mesh makeRectDecal(const Eigen::Vector3f& center, const Eigen::Vector3f& u,
                   const Eigen::Vector3f& v, const Eigen::Vector3f& normal, float halfU,
                   float halfV, const Color& color, const Lift& lift) {
  constexpr int kSteps = 8;
  Mesh m;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      const float su = -1 + 2 * static_cast<float>(i) / kSteps;
      const float sv = -1 + 2 * static_cast<float>(j) / kSteps;
      m.vertices.push_back({lift(center + su * halfU * u + sv * halfV * v), normal, color});
    }
  }
  const bool ccw = u.cross(v).dot(normal) > 0;
  for (std::uint32_t i = 0; i < kSteps; ++i) {
    for (std::uint32_t j = 0; j < kSteps; ++j) {
      const std::uint32_t a = i * (kSteps + 1) + j, b = a + kSteps + 1, c = b + 1, d = a + 1;
      if (ccw) {
        m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
      } else {
        m.indices.insert(m.indices.end(), {a, c, b, a, d, c});
      }
    }
  }
  return m;
}

void addWingMarking(MeshBuilder& b, const Wing& w, float x, float y, bool upper,
                    const Livery& livery) {
  const Eigen::Vector3f normal(0, 0, upper ? 1.0f : -1.0f);
  const Eigen::Vector3f center(x, y, 0);
  const Eigen::Vector3f u = Eigen::Vector3f::UnitX(), v = Eigen::Vector3f::UnitY();
  auto onSurface = [&w, upper](float offset) -> Lift {
    return [&w, upper, offset](const Eigen::Vector3f& p) {
      return Eigen::Vector3f(p.x(), p.y(), w.surfaceZ(p.x(), p.y(), upper) + offset);
    };
  };
  const float side = upper ? 1.0f : -1.0f;
  const float r = 0.42f * w.chord;
  if (livery.roundels) {
    b.add(makeAnnulusDecal(center, u, v, normal, 0.0f, r, kRoundelBlue, onSurface(side * 0.006f)));
    b.add(
        makeAnnulusDecal(center, u, v, normal, 0.0f, r * 0.66f, kWhite, onSurface(side * 0.009f)));
    b.add(makeAnnulusDecal(center, u, v, normal, 0.0f, r * 0.32f, kRoundelRed,
                           onSurface(side * 0.012f)));
  } else {
    b.add(makeRectDecal(center, u, v, normal, r, r, kWhite, onSurface(side * 0.006f)));
    b.add(makeRectDecal(center, u, v, normal, r * 0.85f, r * 0.25f, kBlack,
                        onSurface(side * 0.009f)));
    b.add(makeRectDecal(center, u, v, normal, r * 0.25f, r * 0.85f, kBlack,
                        onSurface(side * 0.009f)));
  }
}

Station fuselageAt(float x) {
  const auto& s = kFuselageStations;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (x <= s[i].x && x >= s[i + 1].x) {
      const float t = (s[i].x - x) / (s[i].x - s[i + 1].x);
      auto mix = [t](float a, float b) { return a + t * (b - a); };
      return {x, mix(s[i].halfWidth, s[i + 1].halfWidth), mix(s[i].bottom, s[i + 1].bottom),
              mix(s[i].top, s[i + 1].top)};
    }
  }
  return x > s.front().x ? s.front() : s.back();
}

LoftSection fuselageSection(const Station& st, float scale, const Color& sides,
                            const Color& belly) {
  constexpr int kPoints = 28;
  const float zc = kDeckZ + (st.bottom + st.top) / 2, hh = (st.top - st.bottom) / 2 * scale;
  LoftSection ring;
  for (int i = 0; i < kPoints; ++i) {
    const float t = 2 * kPi * static_cast<float>(i) / kPoints;
    const float c = std::cos(t), s = std::sin(t);
    const float exponent = s > 0 ? 2.0f / 2.3f : 2.0f / 3.5f;
    const float y = st.halfWidth * scale * std::copysign(std::pow(std::abs(c), exponent), c);
    const float z = hh * std::copysign(std::pow(std::abs(s), exponent), s);
    ring.push_back({{st.x, y, zc + z}, z < -0.6f * hh ? belly : sides});
  }
  return ring;
}

Mesh loftStations(const std::vector<Station>& stations, const Color& sides, const Color& belly) {
  std::vector<LoftSection> sections;
  for (const Station& st : stations) sections.push_back(fuselageSection(st, 1.0f, sides, belly));
  return makeLoft(sections);
}

Mesh makePlate(const std::vector<Eigen::Vector2f>& outline, float thickness, const Color& color) {
  std::vector<LoftSection> sections(2);
  for (const auto& p : outline) {
    sections[0].push_back({{p.x(), -thickness / 2, p.y()}, color});
    sections[1].push_back({{p.x(), thickness / 2, p.y()}, color});
  }
  return makeLoft(sections);
}

void addStrut(MeshBuilder& b, const Eigen::Vector3f& from, const Eigen::Vector3f& to, float along,
              float across, const Color& color) {
  static const Mesh unit = makeCylinder(1.0f, 1.0f, 12, {1, 1, 1});
  Mesh tinted = unit;
  for (Vertex& v : tinted.vertices) v.color = color;
  b.add(tinted, segmentTransform(from, to, along, across, Eigen::Vector3f::UnitX()));
}

Mesh makePropeller() {
  // One blade along +z, chord twisted to the local helix angle of a 2.2 m pitch.
  const std::vector<std::array<float, 3>> profile{// radius, chord, thickness
                                                  {0.10f, 0.10f, 0.06f},  {0.25f, 0.15f, 0.045f},
                                                  {0.45f, 0.19f, 0.032f}, {0.70f, 0.20f, 0.024f},
                                                  {0.95f, 0.19f, 0.019f}, {1.20f, 0.16f, 0.015f},
                                                  {1.35f, 0.11f, 0.012f}, {1.42f, 0.05f, 0.010f}};
  constexpr float kPitch = 2.2f;
  std::vector<LoftSection> sections;
  for (const auto& [r, chord, thick] : profile) {
    const float beta = std::atan(kPitch / (2 * kPi * r));
    const Eigen::Vector3f chordDir(std::sin(beta), std::cos(beta), 0);
    const Eigen::Vector3f thickDir(std::cos(beta), -std::sin(beta), 0);
    LoftSection ring;
    for (int i = 0; i < 16; ++i) {
      const float t = 2 * kPi * static_cast<float>(i) / 16;
      ring.push_back({Eigen::Vector3f(0, 0, r) + chord / 2 * std::cos(t) * chordDir +
                          thick / 2 * std::sin(t) * thickDir,
                      kWood});
    }
    sections.push_back(std::move(ring));
  }
  const Mesh blade = makeLoft(sections);
  MeshBuilder b;
  b.add(blade);
  b.add(blade, rotation(kPi, Eigen::Vector3f::UnitX()));
  b.add(makeCylinder(0.10f, 0.2f, 20, kWood), translation(-0.1f, 0, 0) * kZtoX);
  b.add(makeCylinder(0.035f, 0.08f, 12, kSteel), translation(0.1f, 0, 0) * kZtoX);
  return b.take();
}

Mesh makeWheel(const Livery& livery) {
  // A tyre lofted across its width, with fabric hub covers on both faces.
  const std::vector<std::array<float, 2>> profile{
      {-0.07f, 0.27f},  {-0.06f, 0.32f}, {-0.035f, 0.355f}, {0.0f, 0.37f},
      {0.035f, 0.355f}, {0.06f, 0.32f},  {0.07f, 0.27f}};
  std::vector<LoftSection> sections;
  for (const auto& [y, r] : profile) {
    LoftSection ring;
    for (int i = 0; i < 32; ++i) {
      const float t = 2 * kPi * static_cast<float>(i) / 32;
      ring.push_back({{r * std::cos(t), y, r * std::sin(t)}, livery.tyre});
    }
    sections.push_back(std::move(ring));
  }
  MeshBuilder b;
  b.add(makeLoft(sections));
  b.add(makeCylinder(0.265f, 0.15f, 32, livery.lower), kZtoY * translation(0, 0, -0.075f));
  b.add(makeCylinder(0.05f, 0.17f, 12, kSteel), kZtoY * translation(0, 0, -0.085f));
  return b.take();
}

Mesh makeRudderStripes(const Livery& livery) {
  // Blue at the rudder post, white, red at the trailing edge; a rounded top.
  constexpr float kHinge = -3.95f, kDepth = 0.5f;
  auto top = [](float x) {
    const float s = (kHinge - x) / kDepth;
    return kDeckZ + 0.72f - 0.28f * s * s;
  };
  auto bottom = [](float x) { return kDeckZ - 0.34f + 0.12f * (kHinge - x) / kDepth; };
  const std::array<Color, 3> colors = livery.roundels
                                          ? std::array<Color, 3>{kRoundelBlue, kWhite, kRoundelRed}
                                          : std::array<Color, 3>{livery.upper, kWhite, kBlack};
  MeshBuilder b;
  for (int k = 0; k < 3; ++k) {
    std::vector<Eigen::Vector2f> outline;
    const float x0 = kHinge - kDepth * static_cast<float>(k) / 3;
    const float x1 = kHinge - kDepth * static_cast<float>(k + 1) / 3;
    for (int i = 0; i <= 4; ++i) {
      const float x = x0 + (x1 - x0) * static_cast<float>(i) / 4;
      outline.emplace_back(x, bottom(x));
    }
    for (int i = 4; i >= 0; --i) {
      const float x = x0 + (x1 - x0) * static_cast<float>(i) / 4;
      outline.emplace_back(x, top(x));
    }
    b.add(makePlate(outline, 0.03f, colors[static_cast<std::size_t>(k)]));
  }
  return b.take();
}

Mesh makeFin(const Livery& livery) {
  // Vertical symmetric sections from inside the fuselage up, the leading edge swept.
  std::vector<LoftSection> sections;
  const Wing section{1, 1, 0, 0, 0, 0.10f, 0, 1};  // only its thickness form is used
  for (float h : {-0.08f, 0.2f, 0.45f, 0.62f}) {
    const float te = -3.95f, le = -3.3f - 0.55f * std::max(0.0f, h) / 0.62f;
    const float c = le - te;
    LoftSection ring;
    for (int i = 0; i < 20; ++i) {
      const float t = 2 * kPi * static_cast<float>(i) / 20;
      const float u = 0.5f * (1 + std::cos(t));
      const float y = std::copysign(section.halfThickness(u) * c, std::sin(t));
      ring.push_back({{le - u * c, y, kDeckZ + h}, livery.upper});
    }
    sections.push_back(std::move(ring));
  }
  return makeLoft(sections);
}

}  // namespace gimbal::scene::biplane
