#include "scene/high_contrast.hpp"

#include <algorithm>
#include <cmath>

#include "scene/draw.hpp"

namespace gimbal::scene {

namespace {

double relativeLuminance(const Eigen::Vector3f& rgb) {
  const auto linear = [](double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(rgb.x()) + 0.7152 * linear(rgb.y()) + 0.0722 * linear(rgb.z());
}

// `color` blended toward white just enough to reach `ratio` against `background` (which
// is dark here), keeping its hue as far as it can.
Eigen::Vector3f readable(const Eigen::Vector3f& color, const Eigen::Vector3f& background,
                         double ratio) {
  Eigen::Vector3f c = color;
  for (float t = 0.05f; contrastRatio(c, background) < ratio && t <= 1.0f; t += 0.05f) {
    c = (1.0f - t) * color + t * Eigen::Vector3f::Ones();
  }
  return c;
}

}  // namespace

void applyHighContrast(Scene& scene) {
  scene.environment.skyZenith = {0.00f, 0.02f, 0.07f};
  scene.environment.skyHorizon = {0.04f, 0.06f, 0.14f};
  scene.environment.ground = {0.07f, 0.09f, 0.07f};
  // Lines against the lighter end of the sky, labels against their box.
  for (LineBatch& batch : scene.lines) {
    batch.widthPx *= 1.5f;
    for (LineVertex& v : batch.vertices) {
      v.color = opaque(readable(v.color.head<3>(), scene.environment.skyHorizon, 3.0));
    }
  }
  for (Label& label : scene.labels) {
    label.color = opaque(readable(label.color.head<3>(), kLabelBox, 4.5));
  }
}

Eigen::Vector3f labelInk(const Eigen::Vector3f& color, bool highContrast) {
  const float opacity = highContrast ? 1.0f : kLabelBoxOpacity;
  const Eigen::Vector3f behind = opacity * kLabelBox + (1.0f - opacity) * Eigen::Vector3f::Ones();
  return readable(color, behind, 4.5);
}

double contrastRatio(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const double la = relativeLuminance(a), lb = relativeLuminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

}  // namespace gimbal::scene
