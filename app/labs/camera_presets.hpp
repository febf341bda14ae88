// The side and top views that labs offer among their camera presets, around a centre.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "labs/lab.hpp"
#include "scene/camera.hpp"

namespace gimbal::labs {

// The presets of a lab without a close-up: its automatic camera `base`, and the side and
// top views around `centre`; the close-up, not offered (or a lab's own), gives `base`. The
// side view looks from −y, a little above, `distance` out; the top view straight down,
// nose (x) up the screen. Both keep `base`'s lens.
std::vector<CameraPreset> autoSideTopPresets();
scene::Camera autoSideTopCamera(CameraView view, const scene::Camera& base,
                                const Eigen::Vector3f& centre, float distance);

// Whether `lab`'s preset `view` is recomputed every frame from the state (the gunner's eye).
bool followsState(const Lab& lab, CameraView view);

}  // namespace gimbal::labs
