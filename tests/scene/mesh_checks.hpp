// Structural checks shared by the mesh and model tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "scene/scene.hpp"

namespace gimbal::scene::testing {

// Indices in range, whole triangles, unit normals.
inline ::testing::AssertionResult isWellFormed(const Mesh& m) {
  if (m.vertices.empty() || m.indices.empty() || m.indices.size() % 3 != 0)
    return ::testing::AssertionFailure() << "empty or not whole triangles";
  for (std::uint32_t i : m.indices)
    if (i >= m.vertices.size())
      return ::testing::AssertionFailure() << "index " << i << " out of range";
  for (const Vertex& v : m.vertices)
    if (std::abs(v.normal.norm() - 1.0f) > 1e-4f)
      return ::testing::AssertionFailure() << "normal of length " << v.normal.norm();
  return ::testing::AssertionSuccess();
}

// Closed and consistently wound: with vertices welded by position, every directed edge
// of a non-degenerate triangle is matched by exactly one opposite edge.
inline ::testing::AssertionResult isClosed(const Mesh& m) {
  std::map<std::tuple<long, long, long>, int> ids;
  std::vector<int> weld;
  for (const Vertex& v : m.vertices) {
    const auto key =
        std::make_tuple(std::lround(v.position.x() * 1e5f), std::lround(v.position.y() * 1e5f),
                        std::lround(v.position.z() * 1e5f));
    weld.push_back(ids.emplace(key, static_cast<int>(ids.size())).first->second);
  }
  std::map<std::pair<int, int>, int> edges;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const int a = weld[m.indices[t]], b = weld[m.indices[t + 1]], c = weld[m.indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    ++edges[{a, b}];
    ++edges[{b, c}];
    ++edges[{c, a}];
  }
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1)
      return ::testing::AssertionFailure()
             << "edge " << edge.first << "→" << edge.second << " used " << count
             << " times, reverse " << (reverse == edges.end() ? 0 : reverse->second);
  }
  return ::testing::AssertionSuccess();
}

// Every triangle's geometric normal (from its winding) agrees with its vertex normals:
// counter-clockwise front faces.
inline ::testing::AssertionResult windingMatchesNormals(const Mesh& m) {
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const Vertex &a = m.vertices[m.indices[t]], &b = m.vertices[m.indices[t + 1]],
                 &c = m.vertices[m.indices[t + 2]];
    const Eigen::Vector3f face = (b.position - a.position).cross(c.position - a.position);
    if (face.norm() < 1e-9f) continue;
    if (face.dot(a.normal + b.normal + c.normal) <= 0.0f)
      return ::testing::AssertionFailure() << "triangle " << t / 3 << " faces against its normals";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace gimbal::scene::testing
