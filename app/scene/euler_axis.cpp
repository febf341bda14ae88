#include "scene/euler_axis.hpp"

#include "core/quaternion.hpp"
#include "scene/draw.hpp"
#include "scene/euler_gimbal.hpp"
#include "scene/models.hpp"

namespace gimbal::scene {

void addEulerAxis(Scene& scene, const Eigen::Matrix3d& R) {
  const EulerParams::AxisAngle aa = fromActive(R).toAxisAngle();
  const Eigen::Vector4f white(1.0f, 1.0f, 1.0f, 1.0f);
  const Eigen::Vector3f a = aa.axis.cast<float>();
  const float reach = kGimbalRingRadius[0] + 0.9f;
  LineBatch axis = batch(kTagEulerAxis, 4.0f, false);
  segment(axis, kGimbalCenter - reach * a, kGimbalCenter + reach * a, white);
  // The turn itself: a direction across the axis carried round by φ, as R carries it.
  arc(axis, kGimbalCenter, aa.axis, aa.axis.unitOrthogonal(), aa.angle, 1.9f, white);
  scene.lines.push_back(std::move(axis));
  scene.labels.push_back({kGimbalCenter + (reach + 0.3f) * a,
                          "Euler's axis: one turn of " + degreesText(aa.angle), white});
}

}  // namespace gimbal::scene
