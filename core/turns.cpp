#include "core/turns.hpp"

#include <algorithm>
#include <cmath>

namespace gimbal {

Eigen::Vector3d anglesAfterTurns(const Eigen::Vector3d& angles, double turns) {
  Eigen::Vector3d partial;
  for (int i = 0; i < 3; ++i) partial[i] = angles[i] * std::clamp(turns - i, 0.0, 1.0);
  return partial;
}

SequenceTurns SequenceTurns::of(const EulerSequence& sequence, const Eigen::Vector3d& angles) {
  SequenceTurns t;
  t.sequence = sequence;
  t.angles = angles;
  t.after[0] = Eigen::Matrix3d::Identity();
  t.productAfter[0] = EulerParams::identity();
  for (std::size_t i = 0; i < 3; ++i) {
    const int axis = sequence.axes[i];
    const double angle = angles[static_cast<int>(i)];
    const Eigen::Matrix3d turn = axisRotation(axis, angle);
    t.factor[i] = EulerParams::fromAxisAngle(Eigen::Vector3d::Unit(axis), angle);
    if (sequence.intrinsic) {
      t.axis[i] = t.after[i] * Eigen::Vector3d::Unit(axis);
      t.after[i + 1] = t.after[i] * turn;
      t.productAfter[i + 1] = t.productAfter[i] * t.factor[i];
    } else {
      t.axis[i] = Eigen::Vector3d::Unit(axis);
      t.after[i + 1] = turn * t.after[i];
      t.productAfter[i + 1] = t.factor[i] * t.productAfter[i];
    }
  }
  t.firstAxisAtThird = sequence.intrinsic
                           ? t.axis[0]
                           : Eigen::Vector3d(axisRotation(sequence.axes[1], angles[1]) * t.axis[0]);
  return t;
}

std::string SequenceTurns::axisName(int i) const {
  static const char* const kLetters[3] = {"x", "y", "z"};
  static const char* const kPrimes[3] = {"", "′", "″"};
  return std::string(kLetters[sequence.axes[static_cast<std::size_t>(i)]]) +
         (sequence.intrinsic ? kPrimes[i] : "");
}

double SequenceTurns::thirdFromFirst() const {
  return std::atan2(axis[2].cross(firstAxisAtThird).norm(),
                    std::abs(axis[2].dot(firstAxisAtThird)));
}

Eigen::Matrix3d SequenceTurns::at(double turns) const {
  return eulerToMatrix(sequence, anglesAfterTurns(angles, turns));
}

}  // namespace gimbal
