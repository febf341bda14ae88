// Quaternion attitude control with its Lyapunov function (docs/math.md §5; §4.2 of the second
// lecture notes).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/kinematics.hpp"
#include "core/quaternion.hpp"

namespace gimbal {

struct RigidBody {
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // I, body frame
};

struct AttitudeState {
  EulerParams q;                                    // body attitude (active)
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  // body rates, rad/s
};

// u = −K_d ω − k ε_e (eq. 10). With `useSignEta`, u = −K_d ω − k·sign(η_e)·ε_e, which
// takes the short way round instead of unwinding (§5).
struct AttitudeController {
  Eigen::Matrix3d Kd = Eigen::Matrix3d::Identity();
  double k = 1.0;
  bool useSignEta = false;
  EulerParams desired;

  Eigen::Vector3d torque(const AttitudeState& s) const;
};

// The equilibrium the law steers η_e towards: +1 for the plain law, sign(η_e) with
// `useSignEta` (§5). The error left to go is then the turn of targetEta·q_e.
double targetEta(const AttitudeController& c, const EulerParams& qe);

// V = ½ωᵀIω + k[ε_eᵀε_e + (η_e − 1)²] and V̇ = −ωᵀK_dω (§5). With `useSignEta` the
// law's equilibrium is η_e = sign(η_e), so V uses (η_e − sign(η_e))² instead; V̇ is the
// same.
double lyapunov(const RigidBody& body, const AttitudeController& c, const AttitudeState& s);
double lyapunovRate(const AttitudeController& c, const AttitudeState& s);

// dV/dt term by term (§5, stability), each from its own formula so that the cancellation
// shows in the numbers: V̇ = ωᵀIω̇ + 2k[ε_eᵀε̇_e + (η_e − s)η̇_e] with s = targetEta, where
// ωᵀIω̇ = ωᵀu − ωᵀ(ω×Iω), the gyroscopic term is 0 (ω×Iω ⊥ ω), and the error kinematics
// (eq. 9 for q_e, the desired attitude fixed) make the bracket ½·s·ωᵀε_e; u's −k·s·ε_e
// cancels it, leaving −ωᵀK_dω.
struct LyapunovTerms {
  double target;         // s, the η_e the law steers to: 1 for the plain law, else ±1
  double kineticRate;    // ωᵀIω̇
  double gyroscopic;     // ωᵀ(ω×Iω), 0 to rounding
  double powerOfU;       // ωᵀu
  double damping;        // −ωᵀK_dω
  double stiffnessWork;  // −k·s·ωᵀε_e, u's other part: powerOfU = damping + stiffnessWork
  double potentialRate;  // 2k[ε_eᵀε̇_e + (η_e − s)η̇_e] = k·s·ωᵀε_e
  double total() const { return kineticRate + potentialRate; }
};
LyapunovTerms lyapunovTerms(const RigidBody& body, const AttitudeController& c,
                            const AttitudeState& s);

// Plant I ω̇ + ω×Iω = u with eq. 9, integrated by RK4 on the full state.
AttitudeState stepAttitude(const RigidBody& body, const AttitudeController& c,
                           const AttitudeState& s, double h);

// The fastest rate, 1/s, of the closed loop from `start` (diagonal I and K_d, as the app
// builds them): the larger of (1) per axis the faster root of I_i λ² + D_i λ ∓ k/2 = 0, the
// loop linearised at the goal (+, where ε_e ≈ θ/2) and at the point the plain law leaves (−),
// and (2) the largest body rate the run can reach, √(2V(0)/I_min), as V never rises.
double fastestClosedLoopRate(const RigidBody& body, const AttitudeController& c,
                             const AttitudeState& start);
// kRk4StableProduct / fastestClosedLoopRate: the longest step whose run stays stable.
double longestStableStep(const RigidBody& body, const AttitudeController& c,
                         const AttitudeState& start);

struct SimulationSample {
  double t;
  AttitudeState state;
  double V;
  EulerParams qe;          // q_d* ⊗ q; η_e is qe.eta
  Eigen::Vector3d torque;  // u
  double Vdot;             // −ωᵀK_dω
  double angleTurned;      // ∫|ω| dt from the start, radians (trapezoidal rule)

  // Whether every number above is finite: false once an unstable step has overflowed.
  bool finite() const;
};

// Steps the closed loop by h (stepAttitude) and keeps the current sample, for callers that
// look at every step without storing them all.
class AttitudeSimulation {
 public:
  AttitudeSimulation(const RigidBody& body, const AttitudeController& c,
                     const AttitudeState& initial, double h);

  void step();
  long stepIndex() const { return n_; }
  const SimulationSample& sample() const { return current_; }
  // The largest rise of V from one step to the next so far; 0 if it never rose. V̇ ≤ 0, so
  // anything above 0 is integration error.
  double maxLyapunovIncrease() const { return maxIncrease_; }

 private:
  SimulationSample sampleOf(const AttitudeState& s, double t, double angleTurned) const;

  RigidBody body_;
  AttitudeController controller_;
  double h_;
  long n_ = 0;
  SimulationSample current_;
  double maxIncrease_ = 0.0;
};

// The number of steps of h that reach `duration`: ceil(duration/h), except that a ratio
// within rounding of a whole number counts as that number (10 s in steps of 0.01 s is
// 1000). A whole number in a double, so that callers can reject an absurd count before
// converting it.
double stepCount(double h, double duration);

struct SimulationResult {
  std::vector<SimulationSample> samples;
  // The total angle the body turned through, radians: the integral of |ω| dt.
  double angleTurned = 0.0;
  double maxLyapunovIncrease = 0.0;  // see AttitudeSimulation
};
// Every step from t = 0 to stepCount(h, duration)·h.
SimulationResult simulateAttitude(const RigidBody& body, const AttitudeController& c,
                                  const AttitudeState& initial, double h, double duration);

}  // namespace gimbal
