#include "render/label_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "render/camera.hpp"

namespace gimbal::render {

namespace {

constexpr float kGap = 6.0f;     // between the anchor and the text
constexpr float kMargin = 5.0f;  // kept between two labels (their boxes, 2 px wider, apart)
constexpr int kNudges = 6;       // steps up and down tried on each side
constexpr int kRings = 6;        // then rings farther out, a line height apart,
constexpr int kRingSteps = 16;   // with places this many around each

bool inside(const Eigen::Vector2f& topLeft, const Eigen::Vector2f& size, const scene::Viewport& v) {
  return topLeft.x() >= v.x && topLeft.y() >= v.y && topLeft.x() + size.x() <= v.x + v.width &&
         topLeft.y() + size.y() <= v.y + v.height;
}

}  // namespace

bool overlap(const PlacedLabel& a, const PlacedLabel& b) {
  return a.topLeft.x() < b.topLeft.x() + b.size.x() + kMargin &&
         b.topLeft.x() < a.topLeft.x() + a.size.x() + kMargin &&
         a.topLeft.y() < b.topLeft.y() + b.size.y() + kMargin &&
         b.topLeft.y() < a.topLeft.y() + a.size.y() + kMargin;
}

std::vector<PlacedLabel> placeLabels(const scene::Scene& scene, const scene::Viewport& viewport,
                                     const std::vector<Eigen::Vector2f>& sizes) {
  std::vector<PlacedLabel> placed;
  const Eigen::Vector2f offset(static_cast<float>(viewport.x), static_cast<float>(viewport.y));
  for (const bool optional : {false, true}) {
    for (std::size_t i = 0; i < scene.labels.size(); ++i) {
      const scene::Label& label = scene.labels[i];
      if (label.optional != optional) continue;
      Eigen::Vector2f anchor;
      if (!projectToPixel(scene.camera, label.position, viewport.width, viewport.height, anchor)) {
        continue;
      }
      anchor += offset;
      const Eigen::Vector2f size = sizes[i];
      const std::array<Eigen::Vector2f, 4> sides = {
          Eigen::Vector2f(anchor.x() + kGap, anchor.y() - size.y() / 2),             // right
          Eigen::Vector2f(anchor.x() - kGap - size.x(), anchor.y() - size.y() / 2),  // left
          Eigen::Vector2f(anchor.x() - size.x() / 2, anchor.y() - kGap - size.y()),  // above
          Eigen::Vector2f(anchor.x() - size.x() / 2, anchor.y() + kGap)};            // below
      const auto free = [&](const Eigen::Vector2f& at) {
        if (!inside(at, size, viewport)) return false;
        const PlacedLabel candidate{i, at, size, anchor};
        return std::none_of(placed.begin(), placed.end(),
                            [&](const PlacedLabel& p) { return overlap(candidate, p); });
      };
      std::optional<Eigen::Vector2f> spot;
      for (int nudge = 0; nudge <= kNudges && !spot; ++nudge) {
        for (const Eigen::Vector2f& side : sides) {
          for (const float sign : {1.0f, -1.0f}) {
            const Eigen::Vector2f at = side + Eigen::Vector2f(0, sign * nudge * 0.6f * size.y());
            if (free(at)) {
              spot = at;
              break;
            }
          }
          if (spot) break;
        }
      }
      // Crowded: out in rings around the anchor, a line height farther each time.
      bool away = false;
      for (int ring = 1; ring <= kRings && !spot; ++ring) {
        const float reach = kGap + static_cast<float>(ring) * size.y();
        for (int k = 0; k < kRingSteps && !spot; ++k) {
          const float turn =
              2.0f * static_cast<float>(EIGEN_PI) * static_cast<float>(k) / kRingSteps;
          const Eigen::Vector2f centre =
              anchor + Eigen::Vector2f(std::cos(turn) * (size.x() / 2 + reach),
                                       std::sin(turn) * (size.y() / 2 + reach));
          if (free(centre - size / 2)) {
            spot = centre - size / 2;
            away = true;
          }
        }
      }
      if (spot) placed.push_back({i, *spot, size, anchor, away});
    }
  }
  return placed;
}

}  // namespace gimbal::render
