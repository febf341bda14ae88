#include "scene/meshes.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace gimbal::scene {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;

std::uint32_t index(const Mesh& m) { return static_cast<std::uint32_t>(m.vertices.size()); }

void addVertex(Mesh& m, const Eigen::Vector3f& p, const Eigen::Vector3f& n, const Color& c) {
  m.vertices.push_back({p, n.normalized(), c});
}

void addTriangle(Mesh& m, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  m.indices.insert(m.indices.end(), {a, b, c});
}

// Newell's method: the area-weighted normal of a closed polygon, for any winding.
Eigen::Vector3f polygonNormal(const std::vector<Eigen::Vector3f>& ring) {
  Eigen::Vector3f n = Eigen::Vector3f::Zero();
  for (std::size_t i = 0; i < ring.size(); ++i) n += ring[i].cross(ring[(i + 1) % ring.size()]);
  return n;
}

Eigen::Vector3f centroid(const std::vector<Eigen::Vector3f>& ring) {
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (const auto& p : ring) c += p;
  return c / static_cast<float>(ring.size());
}

// A flat fan over `ring`, facing along `normal` (unit); the ring runs counter-clockwise
// about `normal` when `ccw` is set.
void addCap(Mesh& m, const std::vector<Eigen::Vector3f>& ring, const std::vector<Color>& colors,
            const Eigen::Vector3f& normal, bool ccw) {
  const std::uint32_t center = index(m);
  Color mean = Color::Zero();
  for (const auto& c : colors) mean += c;
  addVertex(m, centroid(ring), normal, mean / static_cast<float>(colors.size()));
  const std::uint32_t first = index(m);
  for (std::size_t i = 0; i < ring.size(); ++i) addVertex(m, ring[i], normal, colors[i]);
  const auto n = static_cast<std::uint32_t>(ring.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = first + i, b = first + (i + 1) % n;
    if (ccw) {
      addTriangle(m, center, a, b);
    } else {
      addTriangle(m, center, b, a);
    }
  }
}

}  // namespace

void MeshBuilder::add(const Mesh& part, const Eigen::Affine3f& transform) {
  const std::uint32_t base = index(mesh_);
  const Eigen::Matrix3f linear = transform.linear();
  const Eigen::Matrix3f normalMatrix = linear.inverse().transpose();
  for (const Vertex& v : part.vertices) {
    mesh_.vertices.push_back(
        {transform * v.position, (normalMatrix * v.normal).normalized(), v.color});
  }
  const bool mirrored = linear.determinant() < 0.0f;
  for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
    const std::uint32_t a = base + part.indices[i], b = base + part.indices[i + 1],
                        c = base + part.indices[i + 2];
    if (mirrored) {
      addTriangle(mesh_, a, c, b);
    } else {
      addTriangle(mesh_, a, b, c);
    }
  }
}

Mesh makeBox(const Eigen::Vector3f& size, const Color& color) {
  Mesh m;
  const Eigen::Vector3f h = size / 2.0f;
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      // u × v = n, so corners listed (−u−v, +u−v, +u+v, −u+v) run counter-clockwise.
      Eigen::Vector3f u = Eigen::Vector3f::Zero(), v = Eigen::Vector3f::Zero();
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) u = -u;
      const std::uint32_t first = index(m);
      constexpr std::array<std::pair<float, float>, 4> corners{
          {{-1.f, -1.f}, {1.f, -1.f}, {1.f, 1.f}, {-1.f, 1.f}}};
      for (const auto& [su, sv] : corners) {
        addVertex(m, (n + su * u + sv * v).cwiseProduct(h), n, color);
      }
      addTriangle(m, first, first + 1, first + 2);
      addTriangle(m, first, first + 2, first + 3);
    }
  }
  return m;
}

Mesh makeCylinder(float radius, float length, int segments, const Color& color) {
  std::vector<LoftSection> sections(2);
  for (int i = 0; i < segments; ++i) {
    const float t = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    const Eigen::Vector3f p(radius * std::cos(t), radius * std::sin(t), 0.0f);
    sections[0].push_back({p, color});
    sections[1].push_back({p + Eigen::Vector3f(0, 0, length), color});
  }
  return makeLoft(sections);
}

Mesh makeTube(float outerRadius, float innerRadius, float length, int segments,
              const Color& color) {
  Mesh m;
  const auto n = static_cast<std::uint32_t>(segments);
  // Four rings of vertices per wall so each face gets its own flat or radial normal:
  // outer wall, inner wall, bottom annulus, top annulus.
  auto ringPoint = [&](std::uint32_t i, float r, float z) {
    const float t = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    return Eigen::Vector3f(r * std::cos(t), r * std::sin(t), z);
  };
  auto radial = [&](std::uint32_t i) {
    const float t = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    return Eigen::Vector3f(std::cos(t), std::sin(t), 0.0f);
  };
  // Walls: side = +1 outer (normal outward), −1 inner (normal towards the axis).
  for (float side : {1.0f, -1.0f}) {
    const float r = side > 0 ? outerRadius : innerRadius;
    const std::uint32_t first = index(m);
    for (std::uint32_t i = 0; i < n; ++i) {
      addVertex(m, ringPoint(i, r, 0.0f), side * radial(i), color);
      addVertex(m, ringPoint(i, r, length), side * radial(i), color);
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t b0 = first + 2 * i, t0 = b0 + 1;
      const std::uint32_t b1 = first + 2 * ((i + 1) % n), t1 = b1 + 1;
      if (side > 0) {
        addTriangle(m, b0, b1, t1);
        addTriangle(m, b0, t1, t0);
      } else {
        addTriangle(m, b0, t1, b1);
        addTriangle(m, b0, t0, t1);
      }
    }
  }
  // End annuli: z = 0 faces −z, z = length faces +z.
  for (float end : {0.0f, 1.0f}) {
    const Eigen::Vector3f normal(0, 0, end > 0 ? 1.0f : -1.0f);
    const std::uint32_t first = index(m);
    for (std::uint32_t i = 0; i < n; ++i) {
      addVertex(m, ringPoint(i, outerRadius, end * length), normal, color);
      addVertex(m, ringPoint(i, innerRadius, end * length), normal, color);
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t o0 = first + 2 * i, i0 = o0 + 1;
      const std::uint32_t o1 = first + 2 * ((i + 1) % n), i1 = o1 + 1;
      if (end > 0) {
        addTriangle(m, i0, o0, o1);
        addTriangle(m, i0, o1, i1);
      } else {
        addTriangle(m, i0, o1, o0);
        addTriangle(m, i0, i1, o1);
      }
    }
  }
  return m;
}

Mesh makeTorus(float majorRadius, float minorRadius, int majorSegments, int minorSegments,
               const Color& color) {
  Mesh m;
  const auto nu = static_cast<std::uint32_t>(majorSegments);
  const auto nv = static_cast<std::uint32_t>(minorSegments);
  for (std::uint32_t i = 0; i < nu; ++i) {
    const float u = kTwoPi * static_cast<float>(i) / static_cast<float>(majorSegments);
    const Eigen::Vector3f radial(std::cos(u), std::sin(u), 0.0f);
    for (std::uint32_t j = 0; j < nv; ++j) {
      const float v = kTwoPi * static_cast<float>(j) / static_cast<float>(minorSegments);
      const Eigen::Vector3f n = std::cos(v) * radial + std::sin(v) * Eigen::Vector3f::UnitZ();
      addVertex(m, majorRadius * radial + minorRadius * n, n, color);
    }
  }
  for (std::uint32_t i = 0; i < nu; ++i) {
    for (std::uint32_t j = 0; j < nv; ++j) {
      const std::uint32_t a = i * nv + j, b = ((i + 1) % nu) * nv + j;
      const std::uint32_t c = ((i + 1) % nu) * nv + (j + 1) % nv, d = i * nv + (j + 1) % nv;
      // Along u then along v: ∂p/∂u × ∂p/∂v points away from the centre circle.
      addTriangle(m, a, b, c);
      addTriangle(m, a, c, d);
    }
  }
  return m;
}

Mesh makeSphere(float radius, int slices, int stacks, const Color& color) {
  Mesh m;
  const auto ns = static_cast<std::uint32_t>(slices);
  addVertex(m, Eigen::Vector3f(0, 0, -radius), -Eigen::Vector3f::UnitZ(), color);
  for (int k = 1; k < stacks; ++k) {
    const float theta = kTwoPi / 2.0f * static_cast<float>(k) / static_cast<float>(stacks);
    for (std::uint32_t i = 0; i < ns; ++i) {
      const float phi = kTwoPi * static_cast<float>(i) / static_cast<float>(slices);
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              -std::cos(theta));
      addVertex(m, radius * n, n, color);
    }
  }
  const std::uint32_t top = index(m);
  addVertex(m, Eigen::Vector3f(0, 0, radius), Eigen::Vector3f::UnitZ(), color);
  const auto rings = static_cast<std::uint32_t>(stacks - 1);
  auto at = [&](std::uint32_t ring, std::uint32_t i) { return 1 + ring * ns + i % ns; };
  for (std::uint32_t i = 0; i < ns; ++i) {
    addTriangle(m, 0, at(0, i + 1), at(0, i));
    addTriangle(m, top, at(rings - 1, i), at(rings - 1, i + 1));
    for (std::uint32_t r = 0; r + 1 < rings; ++r) {
      addTriangle(m, at(r, i), at(r, i + 1), at(r + 1, i + 1));
      addTriangle(m, at(r, i), at(r + 1, i + 1), at(r + 1, i));
    }
  }
  return m;
}

Mesh makeLoft(const std::vector<LoftSection>& sections) {
  Mesh m;
  const auto rings = static_cast<std::uint32_t>(sections.size());
  const auto n = static_cast<std::uint32_t>(sections.front().size());
  auto positions = [&](std::size_t k) {
    std::vector<Eigen::Vector3f> ring;
    for (const auto& p : sections[k]) ring.push_back(p.position);
    return ring;
  };
  auto colors = [&](std::size_t k) {
    std::vector<Color> c;
    for (const auto& p : sections[k]) c.push_back(p.color);
    return c;
  };
  const auto firstRing = positions(0), lastRing = positions(rings - 1);
  const Eigen::Vector3f direction = centroid(lastRing) - centroid(firstRing);
  // Faces (a, b, c) below point along ∂p/∂ring × ∂p/∂loft, outward when each ring runs
  // counter-clockwise about the loft direction.
  const bool ccw = polygonNormal(firstRing).dot(direction) > 0.0f;

  std::vector<Eigen::Vector3f> normals(rings * n, Eigen::Vector3f::Zero());
  std::vector<std::uint32_t> sideIndices;
  auto at = [&](std::uint32_t k, std::uint32_t j) { return k * n + j % n; };
  for (std::uint32_t k = 0; k + 1 < rings; ++k) {
    for (std::uint32_t j = 0; j < n; ++j) {
      const std::uint32_t a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
      for (const auto& tri : {std::array{a, b, c}, std::array{a, c, d}}) {
        std::array<std::uint32_t, 3> t = tri;
        if (!ccw) std::swap(t[1], t[2]);
        sideIndices.insert(sideIndices.end(), t.begin(), t.end());
      }
    }
  }
  auto position = [&](std::uint32_t i) { return sections[i / n][i % n].position; };
  for (std::size_t i = 0; i < sideIndices.size(); i += 3) {
    const std::uint32_t a = sideIndices[i], b = sideIndices[i + 1], c = sideIndices[i + 2];
    const Eigen::Vector3f faceNormal =
        (position(b) - position(a)).cross(position(c) - position(a));  // area-weighted
    for (std::uint32_t v : {a, b, c}) normals[v] += faceNormal;
  }
  for (std::uint32_t i = 0; i < rings * n; ++i) {
    addVertex(m, position(i), normals[i], sections[i / n][i % n].color);
  }
  m.indices = std::move(sideIndices);

  const Eigen::Vector3f axis = direction.normalized();
  addCap(m, firstRing, colors(0), -axis, !ccw);
  addCap(m, lastRing, colors(rings - 1), axis, ccw);
  return m;
}

double signedVolume(const Mesh& mesh) {
  double volume = 0.0;
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const Eigen::Vector3d a = mesh.vertices[mesh.indices[i]].position.cast<double>();
    const Eigen::Vector3d b = mesh.vertices[mesh.indices[i + 1]].position.cast<double>();
    const Eigen::Vector3d c = mesh.vertices[mesh.indices[i + 2]].position.cast<double>();
    volume += a.dot(b.cross(c)) / 6.0;
  }
  return volume;
}

Eigen::Vector3f boundsCenter(const Mesh& mesh) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity()), hi = -lo;
  for (const Vertex& v : mesh.vertices) {
    lo = lo.cwiseMin(v.position);
    hi = hi.cwiseMax(v.position);
  }
  return (lo + hi) / 2.0f;
}

Eigen::Affine3f segmentTransform(const Eigen::Vector3f& from, const Eigen::Vector3f& to,
                                 float radiusAlong, float radiusAcross,
                                 const Eigen::Vector3f& alongHint) {
  const Eigen::Vector3f axis = to - from;
  const Eigen::Vector3f z = axis.normalized();
  Eigen::Vector3f x = alongHint - alongHint.dot(z) * z;
  if (x.squaredNorm() < 1e-12f) x = z.unitOrthogonal();
  x.normalize();
  const Eigen::Vector3f y = z.cross(x);
  Eigen::Affine3f t = Eigen::Affine3f::Identity();
  t.linear().col(0) = x * radiusAlong;
  t.linear().col(1) = y * radiusAcross;
  t.linear().col(2) = axis;
  t.translation() = from;
  return t;
}

}  // namespace gimbal::scene
