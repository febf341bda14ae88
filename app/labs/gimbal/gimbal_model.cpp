#include "labs/gimbal/gimbal_model.hpp"

namespace gimbal::labs::gimbal_lab {

ApolloLamp apolloLamp(double distanceDeg) {
  if (distanceDeg < kCoarseAlignDeg) return ApolloLamp::CoarseAlign;
  if (distanceDeg < kGimbalLockLampDeg) return ApolloLamp::GimbalLock;
  return ApolloLamp::Dark;
}

}  // namespace gimbal::labs::gimbal_lab
