#include "core/gimbal_model.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace gimbal {

namespace {

Eigen::Vector3d radians(const Eigen::Vector3d& anglesDeg, double dAlphaDeg = 0.0,
                        double dGammaDeg = 0.0) {
  return {deg2rad(anglesDeg[0] + dAlphaDeg), deg2rad(anglesDeg[1]),
          deg2rad(anglesDeg[2] + dGammaDeg)};
}

}  // namespace

GimbalModel GimbalModel::of(const EulerSequence& sequence, const Eigen::Vector3d& anglesDeg,
                            bool passive) {
  GimbalModel m;
  m.sequence = sequence;
  m.angles = radians(anglesDeg);
  m.R = eulerToMatrix(m.sequence, m.angles);
  m.solution = matrixToEuler(m.sequence, m.R);
  m.axes = gimbalAxes(m.sequence, m.angles);
  m.lockDistanceDeg = gimbal::lockDistanceDeg(m.sequence, anglesDeg[1]);
  m.passive = passive;
  m.shown = passive ? Eigen::Matrix3d(m.R.transpose()) : m.R;
  m.extraction = passive ? fromPassiveRobust(m.shown) : fromActiveRobust(m.shown);
  Eigen::Matrix3d moved = matrixWithOffsets(sequence, anglesDeg, rad2deg(0.3), rad2deg(0.7));
  if (passive) moved.transposeInPlace();
  m.fixedByLock = ((moved - m.shown).cwiseAbs().array() < 1e-9).matrix();
  m.nested = m.sequence.toIntrinsic();
  m.nestedAngles = m.sequence.intrinsic ? m.angles : m.angles.reverse().eval();
  m.writtenIndex = m.sequence.intrinsic ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{2, 1, 0};
  for (std::size_t i = 0; i < 3; ++i) {
    const int axis = m.nested.axes[i];
    m.factors[i] = EulerParams::fromAxisAngle(Eigen::Vector3d::Unit(axis),
                                              m.nestedAngles[static_cast<int>(i)]);
  }
  m.product = (m.factors[0] * m.factors[1] * m.factors[2]).canonical();
  return m;
}

Eigen::Matrix3d matrixWithOffsets(const EulerSequence& sequence, const Eigen::Vector3d& anglesDeg,
                                  double dAlphaDeg, double dGammaDeg) {
  return eulerToMatrix(sequence, radians(anglesDeg, dAlphaDeg, dGammaDeg));
}

void switchKind(EulerSequence& sequence, double& first, double& third) {
  sequence.axes = {sequence.axes[2], sequence.axes[1], sequence.axes[0]};
  sequence.intrinsic = !sequence.intrinsic;
  std::swap(first, third);
}

double lockDistanceDeg(const EulerSequence& sequence, double betaDeg) {
  // remainder() is exact, and so is each subtraction below (Sterbenz): the distance of
  // the very double given.
  const double b = std::abs(std::remainder(betaDeg, 360.0));  // in [0, 180]
  return sequence.isProperEuler() ? std::min(b, 180.0 - b) : std::abs(90.0 - b);
}

const char* combinationSymbol(LockCombination combination) {
  return combination == LockCombination::AlphaPlusGamma ? "α+γ" : "α−γ";
}

}  // namespace gimbal
