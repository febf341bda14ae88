// The attitude-control lab's section of the state: the body, the gains and the law, the
// start and the desired attitude, the run's step and length, and the time shown. Every
// default is docs/math.md §5's example: I = diag(1, 2, 3), k = 1, K_d = 2·1, at rest 350°
// about z from the identity, RK4 at h = 0.01 s over a 30 s run.
#pragma once

#include <Eigen/Core>

namespace gimbal {

enum class ControlLaw {
  Plain,    // u = −K_d ω − k ε_e
  SignEta,  // u = −K_d ω − k·sign(η_e)·ε_e: the short way round
};

// An attitude as Euler's theorem gives it: a turn about an axis (any nonzero length).
struct AxisAngleDeg {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double angleDeg = 0.0;
};

struct ControlState {
  Eigen::Vector3d inertia{1.0, 2.0, 3.0};  // the principal moments, I = diag(I1, I2, I3)
  double k = 1.0;
  // K_d = kd[0]·1, or diag(kd) when `kdPerAxis`.
  Eigen::Vector3d kd{2.0, 2.0, 2.0};
  bool kdPerAxis = false;
  AxisAngleDeg start{Eigen::Vector3d::UnitZ(), 350.0};
  Eigen::Vector3d startRates = Eigen::Vector3d::Zero();  // body rates, rad/s
  AxisAngleDeg desired;                                  // the identity
  ControlLaw law = ControlLaw::Plain;
  double h = 0.01;         // the RK4 step, s
  double duration = 30.0;  // the run's length, s
  double time = 0.0;       // the time shown, within [0, duration] (the file's "t")
  bool compare = false;    // also run the other law and show it as a second ghost

  Eigen::Vector3d kdDiagonal() const { return kdPerAxis ? kd : Eigen::Vector3d::Constant(kd[0]); }
};

}  // namespace gimbal
