// The UI state: everything a preset, a state file, the sliders or the command line set.
// It is the single input of a frame; the core model and the scene are derived from it.
#pragma once

#include <string>

#include "scene/scene.hpp"

namespace gimbal {

enum class SceneKind { Gunner, Gimbal };

struct AppState {
  SceneKind scene = SceneKind::Gunner;

  // Gunner's mount, degrees.
  double azimuthDeg = 30.0;
  double elevationDeg = 25.0;
  bool showTarget = true;
  double targetAzimuthDeg = 30.0;
  double targetElevationDeg = 25.0;

  // Euler gimbal: a scipy-style sequence string and its angles in degrees.
  std::string sequence = "ZYX";
  double alphaDeg = 30.0;
  double betaDeg = 20.0;
  double gammaDeg = 10.0;
  bool passiveMatrix = false;  // show C = Rᵀ instead of R

  scene::Camera camera;  // placed by the scene builder when `autoCamera` is set
  bool autoCamera = true;

  bool showPanels = true;  // ImGui panels drawn into the framebuffer
};

}  // namespace gimbal
