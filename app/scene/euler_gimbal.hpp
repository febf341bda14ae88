// The Euler gimbal as a scene, as the gimbal and rates labs show it: three nested rings
// coloured by axis, their axles (magenta and thick where they align at lock), the aircraft at
// R, its body triad, and at lock the combination that is still determined. Every angle and
// axis comes from the GimbalModel (core/gimbal_model.hpp).
#pragma once

#include "core/gimbal_model.hpp"
#include "scene/scene.hpp"

namespace gimbal::scene {

inline constexpr const char* kTagAxle = "axle";  // one per gimbal ring, outer first
inline constexpr const char* kTagBodyTriad = "body-triad";

// The centre of the gimbal (and of its aircraft).
inline const Eigen::Vector3f kGimbalCenter{0.0f, 0.0f, 4.2f};

// Where ring `ring` (0 outer, 1 middle, 2 inner) is: its frame (the turns of the rings out to
// it), its torus's orientation (whose z is the normal of the plane the ring lies in), its
// radius, and the axle it turns about, all in the world through kGimbalCenter. The scene
// draws the rings from these, and a drag on a ring is read against them.
struct RingPlacement {
  Eigen::Matrix3d frame;
  Eigen::Matrix3d orientation;
  float radius;
  Eigen::Vector3d axle;
};
RingPlacement ringPlacement(const GimbalModel& model, int ring);

// `showDetermined`: at lock, label the combination that is still determined (a lesson
// that asks for it keeps it back). `highlighted`: the ring under the pointer or in the
// hand, drawn lit; -1 for none.
Scene eulerGimbalScene(const GimbalModel& model, const Camera& camera, bool showDetermined = true,
                       int highlighted = -1);

// A 3/4 view of the gimbal.
Camera eulerGimbalCamera(float aspect);

// The decimals β and its distance to lock are printed with: enough near lock that they do
// not read as the lock itself.
int middleDecimals(const GimbalModel& model);

}  // namespace gimbal::scene
