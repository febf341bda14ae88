// The hand-made scene the render tests and render_peer draw: a cube, a line, a label and a
// small panel, so every pass of the renderer and the overlay shows in the pixels.
#pragma once

#include <imgui.h>

#include <Eigen/Geometry>
#include <functional>
#include <memory>

#include "render/overlay.hpp"
#include "scene/scene.hpp"

namespace gimbal::render::test {

constexpr int kWidth = 320;
constexpr int kHeight = 180;
const Eigen::Vector3f kCubeCentre(0, 0, 1.5f);

// A cube of side 2 around the origin, one flat colour, outward counter-clockwise faces.
inline std::shared_ptr<const scene::Mesh> makeCube(const Eigen::Vector3f& color) {
  auto mesh = std::make_shared<scene::Mesh>();
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = sign;
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3) * sign;
      const Eigen::Vector3f v = normal.cross(u);
      const auto first = static_cast<std::uint32_t>(mesh->vertices.size());
      for (const auto& corner : {Eigen::Vector2f(-1, -1), Eigen::Vector2f(1, -1),
                                 Eigen::Vector2f(1, 1), Eigen::Vector2f(-1, 1)}) {
        mesh->vertices.push_back({normal + corner.x() * u + corner.y() * v, normal, color});
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh->indices.push_back(first + i);
    }
  }
  return mesh;
}

inline Eigen::Matrix4f translation(const Eigen::Vector3f& offset) {
  Eigen::Matrix4f matrix = Eigen::Matrix4f::Identity();
  matrix.block<3, 1>(0, 3) = offset;
  return matrix;
}

// The red cube alone, seen from the default camera.
inline scene::Scene cubeScene() {
  scene::Scene scene;
  scene.camera.target = kCubeCentre;
  scene.meshes.push_back({makeCube({0.8f, 0.1f, 0.1f}), translation(kCubeCentre), {}});
  return scene;
}

// The cube with a translucent depth-tested line and a label.
inline scene::Scene fullScene() {
  scene::Scene scene = cubeScene();
  const Eigen::Vector4f yellow(1, 1, 0, 0.7f);
  scene.lines.push_back({{{{-3, 0, 1}, yellow}, {{3, 0, 3}, yellow}}, 4, true, "test"});
  scene.labels.push_back({kCubeCentre, "cube α", {1, 1, 0, 1}});
  return scene;
}

// A fixed-position panel with body and big text, Greek letters and symbols.
inline const std::function<void()>& testPanels() {
  static const std::function<void()> panels = [] {
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::Begin("Gunner", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("elevation 25°  β = 90°");
    ImGui::PushFont(Overlay::bigFont());
    ImGui::Text("DOF 2");
    ImGui::PopFont();
    ImGui::End();
  };
  return panels;
}

}  // namespace gimbal::render::test
