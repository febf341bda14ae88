// The attitude-control lab's scene: the spacecraft at the run's attitude at the time
// shown, the desired attitude as a translucent ghost (while the two differ), the body
// rates ω and the torque u as arrows from the centre, the paths of the nose and of a panel
// tip so far, and the error as an eigenaxis with the turn still to go. With compare, the
// other law's attitude is a second ghost with its own path. Everything comes from the
// ControlModel.
#pragma once

#include "labs/control/control_run.hpp"
#include "scene/scene.hpp"

namespace gimbal::labs::control {

// Tags of the line batches, so tests and tools can find them.
inline constexpr const char* kTagRate = "omega";
inline constexpr const char* kTagTorque = "torque";
inline constexpr const char* kTagNosePath = "nose-path";
inline constexpr const char* kTagPanelPath = "panel-path";
inline constexpr const char* kTagOtherPath = "other-nose-path";
inline constexpr const char* kTagEigenaxis = "eigenaxis";

// The ghost is drawn while the body is further than this from the desired attitude: a
// tenth of a degree moves the panel tips by about a pixel at the automatic camera.
inline constexpr double kGhostToleranceDeg = 0.1;
// Arrow lengths: metres per rad/s of ω and per unit of torque u.
inline constexpr float kRateScale = 5.0f;
inline constexpr float kTorqueScale = 6.0f;

// With `turnConcealed` (a lesson asks which way round the law turns) the eigenaxis has no
// arc and its label no angle still to go: they would answer it.
scene::Scene buildScene(const ControlModel& model, const scene::Camera& camera, bool turnConcealed);

// The angle between the body and the desired attitude, degrees in [0, 180].
double errorDegrees(const SimulationSample& sample);

// A 3/4 view of the spacecraft from above its nose.
scene::Camera autoCamera(float aspect);

}  // namespace gimbal::labs::control
