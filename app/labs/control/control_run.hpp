// The attitude-control lab's core model: a whole run of core/attitude's closed loop for
// the state's settings under one law, every RK4 step from t = 0 to the run's end, with the
// plots' series derived from it once. A frame at time t shows the run's sample after
// stepCount(h, t) steps: the last sample of a fresh run to t, bit for bit. The scene, the
// panel and the lessons all read this one model.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "core/attitude.hpp"
#include "labs/control/control_state.hpp"

namespace gimbal::labs::control {

// The runs are kept whole, so their length is bounded: 100 000 steps is 120 s at h = 1.2 ms,
// about 15 MB a run.
inline constexpr double kMaxSteps = 100000.0;
inline constexpr double kMaxDuration = 120.0;  // s
inline constexpr double kMinStep = 1e-4, kMaxStep = 0.1;
inline constexpr double kMinInertia = 0.1, kMaxInertia = 10.0;

// The core's controller and body for the state's settings under `law`.
AttitudeController controllerOf(const ControlState& s, ControlLaw law);
RigidBody bodyOf(const ControlState& s);
AttitudeState startOf(const ControlState& s);
EulerParams attitudeOf(const AxisAngleDeg& a);
// The longest step that keeps RK4 stable for the state's body, gains and start under either
// law (the comparison runs both): core's longestStableStep.
double longestStableStep(const ControlState& s);

// The turn that is left to go: the rotation of targetEta·q_e, which the law drives to the
// identity. Its axis is the same in the body and the desired frame; its angle is in
// [0, 2π] (past π the plain law still goes that way round: unwinding).
struct RemainingTurn {
  Eigen::Vector3d axis;  // unit; x when nothing is left
  double angle;          // radians
};
RemainingTurn remainingTurn(const AttitudeController& c, const EulerParams& qe);

struct ControlRun {
  ControlLaw law;
  double h;
  AttitudeController controller;
  SimulationResult result;  // every step, t = 0 first

  // The plots' series, one value per sample.
  std::vector<double> time;
  std::vector<double> V, kinetic, potential;  // V = ½ωᵀIω + the rest, as the core computes V
  std::vector<double> VdotDifference;         // central differences of V (one-sided at the ends)
  std::vector<double> Vdot;                   // −ωᵀK_dω
  double largestVdotGap = 0.0;                // max |VdotDifference − Vdot|
  std::vector<double> eta;
  std::vector<double> turnedDeg;  // ∫|ω| dt so far
  std::vector<double> toGoDeg;    // RemainingTurn's angle

  // The sample shown at time t (clamped to the run).
  std::size_t indexAt(double t) const;
  const SimulationSample& sample(std::size_t i) const { return result.samples[i]; }
  const SimulationSample& last() const { return result.samples.back(); }
  // The time from which the angle to go stays within `toleranceDeg` to the end of the run;
  // none if it is still outside at the end.
  std::optional<double> settledFrom(double toleranceDeg) const;
};

std::shared_ptr<const ControlRun> simulateRun(const ControlState& s, ControlLaw law);

// The runs of the latest few settings and laws: the shown law, the compared one and a
// lesson's reference run. Scrubbing or playing the time (and the compare toggle) only
// index into them; any other change runs afresh.
class RunCache {
 public:
  std::shared_ptr<const ControlRun> run(const ControlState& s, ControlLaw law);

 private:
  static constexpr std::size_t kEntries = 4;
  struct Entry {
    ControlState settings;
    ControlLaw law;
    std::shared_ptr<const ControlRun> run;
  };
  std::vector<Entry> entries_;  // the most recently used first
};

// What a frame shows: the state's run at its time, and the other law's when comparing.
struct ControlModel {
  ControlState state;
  std::shared_ptr<const ControlRun> run;
  std::shared_ptr<const ControlRun> other;  // null unless state.compare
  std::size_t index = 0;                    // run->indexAt(state.time), and the same in other

  const SimulationSample& now() const { return run->sample(index); }
  const SimulationSample* otherNow() const { return other ? &other->sample(index) : nullptr; }
};

ControlLaw otherLaw(ControlLaw law);
const char* lawName(ControlLaw law);  // "plain", "sign-eta": the state file's words
// The law as the panels write it: "u = −K_d ω − k ε_e".
const char* lawFormula(ControlLaw law);

}  // namespace gimbal::labs::control
