// Checks that every number a lab shows is finite: in its scene (vertices, matrices, label
// positions) and in its panels' text, which ImGui logs. For the property test and fuzz_labs.
#pragma once

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <string>

#include "labs/lab.hpp"
#include "labs/panels.hpp"
#include "scene/scene.hpp"

namespace gimbal::test {

inline bool finite(const Eigen::MatrixXf& m) { return m.allFinite(); }

// What is wrong with the scene's numbers, or "".
inline std::string sceneProblem(const scene::Scene& scene) {
  if (!finite(scene.camera.eye) || !finite(scene.camera.target) || !finite(scene.camera.up)) {
    return "the camera";
  }
  for (const scene::MeshInstance& m : scene.meshes) {
    if (!finite(m.model)) return "a mesh's model matrix";
    for (const scene::Vertex& v : m.mesh->vertices) {
      if (!finite(v.position) || !finite(v.normal)) return "a mesh vertex";
    }
  }
  for (const scene::LineBatch& batch : scene.lines) {
    for (const scene::LineVertex& v : batch.vertices) {
      if (!finite(v.position)) return "a line vertex of " + batch.tag;
    }
  }
  for (const scene::Label& label : scene.labels) {
    if (!finite(label.position)) return "the position of label " + label.text;
  }
  return "";
}

// "nan" or "inf" as a word of the text (not inside "info"), lower-cased.
inline bool showsANonFiniteNumber(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"nan", "inf"}) {
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
      const bool before = at > 0 && std::isalpha(static_cast<unsigned char>(text[at - 1]));
      const bool after =
          at + 3 < text.size() && std::isalpha(static_cast<unsigned char>(text[at + 3]));
      if (!before && !after) return true;
    }
  }
  return false;
}

// The sidebar's text as ImGui logs it, on the second frame (the first only measures), with
// the rows the sidebar wraps joined again (a space for each break).
inline std::string panelText(const AppState& s, const labs::LabView& view) {
  std::string text;
  for (int frame = 0; frame < 2; ++frame) {
    ImGui::NewFrame();
    if (frame == 1) ImGui::LogToClipboard();
    labs::drawPanels(labs::frameLayout(1280, 720, 1.0f, true, false), s, view);
    if (frame == 1) {
      ImGui::LogFinish();
      text = ImGui::GetClipboardText();
    }
    ImGui::Render();
  }
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

}  // namespace gimbal::test
