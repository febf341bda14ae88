// Where the scene's labels go on screen: beside their anchor, on whichever side (right,
// left, above, below) keeps the text inside the viewport and off every label placed
// before it, nudged up or down if none does, else farther out in a ring around the anchor
// (the overlay then draws a leader line to it). Labels that must be shown are placed first,
// in the scene's order; a label that finds no free place (an optional one, a sky-grid
// value, first of all) is left out: no two placed labels overlap, and none leaves the
// viewport. Pure geometry, so tests check it without GL.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "scene/scene.hpp"

namespace gimbal::render {

struct PlacedLabel {
  std::size_t index;        // into scene.labels
  Eigen::Vector2f topLeft;  // pixels in the framebuffer
  Eigen::Vector2f size;
  Eigen::Vector2f anchor;  // where its world point projects, in the framebuffer
  bool away = false;       // placed out in the ring, not beside the anchor: wants a leader
};

// `sizes[i]` is the text size of scene.labels[i] in pixels. Labels behind the camera are
// left out.
std::vector<PlacedLabel> placeLabels(const scene::Scene& scene, const scene::Viewport& viewport,
                                     const std::vector<Eigen::Vector2f>& sizes);

// Whether two placed labels' boxes overlap.
bool overlap(const PlacedLabel& a, const PlacedLabel& b);

}  // namespace gimbal::render
