// The spacecraft of the control, interpolation and platform labs, built once from meshes.hpp's
// primitives: a foil-wrapped bus, two solar panels on booms along ±y, a dish antenna on +x (the
// nose) and a star tracker on +z, so that every attitude reads at a glance, upside down too. Body
// frame: x the nose, y along the panels, z up; origin at the bus's centre.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "scene/scene.hpp"

namespace gimbal::scene {

struct SpacecraftModels {
  std::shared_ptr<const Mesh> body;
  // The same shape in one flat colour each, for the translucent ghosts: the desired
  // attitude and, when comparing, the other law's attitude.
  std::shared_ptr<const Mesh> desiredGhost;
  std::shared_ptr<const Mesh> otherGhost;
};

const SpacecraftModels& spacecraftModels();

// How the spacecraft scenes look: the bus's foil, a translucent ghost, and the dark sky
// without a ground.
Material foilMaterial();
Material ghostMaterial();
void setSpaceSky(Environment& environment);

// The same shape in one flat colour, for other labs' ghosts. Each call builds a new mesh: keep
// it (the renderer uploads each mesh object once).
std::shared_ptr<const Mesh> flatSpacecraft(const Eigen::Vector3f& color);

// The points whose paths the scene draws: the tip of the antenna's feed and the outer
// corner of the +y panel, in the body frame (metres).
inline const Eigen::Vector3f kNoseTip{1.5f, 0.0f, 0.0f};
inline const Eigen::Vector3f kPanelTip{0.45f, 2.8f, 0.0f};
// The colours of the two ghosts, lit as they are drawn.
inline const Eigen::Vector3f kDesiredGhostColor{0.55f, 0.85f, 1.00f};
inline const Eigen::Vector3f kOtherGhostColor{1.00f, 0.60f, 0.20f};

}  // namespace gimbal::scene
