// The platform lab's scene: one platform at a time (the Controls' view; the plots show both),
// large enough to read its rings. The cluster, a cube with its axes, stays fixed at the
// centre; around it the gimbal rings, coloured by role, each turned by the angles from the
// cluster out to it; the vehicle, the control lab's spacecraft drawn translucent and large,
// carries the outermost axle. At lock the aligned axles turn magenta.
#pragma once

#include "labs/platform/platform_run.hpp"
#include "scene/scene.hpp"

namespace gimbal::labs::platform {

inline constexpr const char* kTagAxle = "axle";  // one per gimbal joint, outermost first
inline constexpr const char* kTagCluster = "cluster-axes";

// The role colours of the gimbals: outer roll, pitch (the three-gimbal middle), inner roll,
// azimuth (the three-gimbal inner).
enum class GimbalRole { OuterRoll, Pitch, InnerRoll, Azimuth };
Eigen::Vector3f roleColor(GimbalRole role);

scene::Scene buildScene(const PlatformModel& model, const scene::Camera& camera);

// A 3/4 view of the platform inside the vehicle, framed for a viewport of `aspect`.
scene::Camera autoCamera(float aspect);

}  // namespace gimbal::labs::platform
