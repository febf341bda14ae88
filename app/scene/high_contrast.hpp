// The high-contrast theme's scene (H in the window, --high-contrast in snapshot): a dark
// sky and ground, and every line opaque and wider, so that lines read at 3:1 or better
// against the sky and labels, drawn on dark boxes, at 4.5:1 or better (WCAG 2).
#pragma once

#include "scene/scene.hpp"

namespace gimbal::scene {

void applyHighContrast(Scene& scene);

// Every scene label is drawn on a box of this colour: opaque in the high-contrast theme,
// of kLabelBoxOpacity otherwise (the scene shows through a little), its text in
// labelInk(), which reads at 4.5:1 or better against the box over the brightest sky.
inline const Eigen::Vector3f kLabelBox{0.0f, 0.0f, 0.0f};
inline constexpr float kLabelBoxOpacity = 0.8f;
// A label's `color` lightened just enough to read at 4.5:1 against its box over white
// (the worst the scene behind it can be), opaque (`highContrast`) or not.
Eigen::Vector3f labelInk(const Eigen::Vector3f& color, bool highContrast);

// WCAG 2's contrast ratio of two display-RGB (sRGB) colours: 1 to 21.
double contrastRatio(const Eigen::Vector3f& a, const Eigen::Vector3f& b);

}  // namespace gimbal::scene
