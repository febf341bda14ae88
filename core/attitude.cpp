#include "core/attitude.hpp"

#include <algorithm>
#include <cmath>

#include "core/kinematics.hpp"

namespace gimbal {

namespace {

struct StateDerivative {
  Eigen::Vector4d qDot;
  Eigen::Vector3d omegaDot;
};

// I ω̇ + ω×Iω = u and eq. 9.
StateDerivative derivative(const RigidBody& body, const AttitudeController& c,
                           const AttitudeState& s) {
  const Eigen::Vector3d u = c.torque(s);
  const Eigen::Vector3d Iw = body.inertia * s.omega;
  return {quaternionRate(s.q, s.omega), body.inertia.ldlt().solve(u - s.omega.cross(Iw))};
}

AttitudeState advance(const AttitudeState& s, const StateDerivative& d, double h) {
  return {EulerParams::fromVector(s.q.toVector() + h * d.qDot), s.omega + h * d.omegaDot};
}

}  // namespace

double targetEta(const AttitudeController& c, const EulerParams& qe) {
  return c.useSignEta && qe.eta < 0.0 ? -1.0 : 1.0;
}

Eigen::Vector3d AttitudeController::torque(const AttitudeState& s) const {
  const EulerParams qe = errorQuaternion(s.q, desired);
  return -Kd * s.omega - k * targetEta(*this, qe) * qe.eps;
}

double lyapunov(const RigidBody& body, const AttitudeController& c, const AttitudeState& s) {
  const EulerParams qe = errorQuaternion(s.q, c.desired);
  const double etaOffset = qe.eta - targetEta(c, qe);
  return 0.5 * s.omega.dot(body.inertia * s.omega) +
         c.k * (qe.eps.squaredNorm() + etaOffset * etaOffset);
}

double lyapunovRate(const AttitudeController& c, const AttitudeState& s) {
  return -s.omega.dot(c.Kd * s.omega);
}

LyapunovTerms lyapunovTerms(const RigidBody& body, const AttitudeController& c,
                            const AttitudeState& s) {
  const EulerParams qe = errorQuaternion(s.q, c.desired);
  const double target = targetEta(c, qe);
  const Eigen::Vector3d& w = s.omega;
  const Eigen::Vector3d u = c.torque(s);
  const Eigen::Vector3d gyro = w.cross(body.inertia * w);
  const Eigen::Vector4d qeRate = quaternionRate(qe, w);  // (ε̇_e, η̇_e)
  LyapunovTerms t;
  t.target = target;
  t.kineticRate = w.dot(u - gyro);
  t.gyroscopic = w.dot(gyro);
  t.powerOfU = w.dot(u);
  t.damping = -w.dot(c.Kd * w);
  t.stiffnessWork = -c.k * target * w.dot(qe.eps);
  t.potentialRate = 2.0 * c.k * (qe.eps.dot(qeRate.head<3>()) + (qe.eta - target) * qeRate[3]);
  return t;
}

AttitudeState stepAttitude(const RigidBody& body, const AttitudeController& c,
                           const AttitudeState& s, double h) {
  const StateDerivative k1 = derivative(body, c, s);
  const StateDerivative k2 = derivative(body, c, advance(s, k1, h / 2));
  const StateDerivative k3 = derivative(body, c, advance(s, k2, h / 2));
  const StateDerivative k4 = derivative(body, c, advance(s, k3, h));
  const StateDerivative mean{(k1.qDot + 2 * k2.qDot + 2 * k3.qDot + k4.qDot) / 6,
                             (k1.omegaDot + 2 * k2.omegaDot + 2 * k3.omegaDot + k4.omegaDot) / 6};
  AttitudeState next = advance(s, mean, h);
  next.q = next.q.normalized();
  return next;
}

double fastestClosedLoopRate(const RigidBody& body, const AttitudeController& c,
                             const AttitudeState& start) {
  const Eigen::Vector3d I = body.inertia.diagonal();
  const Eigen::Vector3d D = c.Kd.diagonal();
  double fastest = std::sqrt(2.0 * lyapunov(body, c, start) / I.minCoeff());
  for (int i = 0; i < 3; ++i) {
    // The larger root's magnitude of I λ² + D λ − k/2 = 0 bounds that of I λ² + D λ + k/2.
    fastest = std::max(fastest, (D[i] + std::sqrt(D[i] * D[i] + 2.0 * c.k * I[i])) / (2.0 * I[i]));
  }
  return fastest;
}

double longestStableStep(const RigidBody& body, const AttitudeController& c,
                         const AttitudeState& start) {
  return kRk4StableProduct / fastestClosedLoopRate(body, c, start);
}

bool SimulationSample::finite() const {
  return std::isfinite(t) && state.q.toVector().allFinite() && state.omega.allFinite() &&
         std::isfinite(V) && qe.toVector().allFinite() && torque.allFinite() &&
         std::isfinite(Vdot) && std::isfinite(angleTurned);
}

AttitudeSimulation::AttitudeSimulation(const RigidBody& body, const AttitudeController& c,
                                       const AttitudeState& initial, double h)
    : body_(body), controller_(c), h_(h), current_(sampleOf(initial, 0.0, 0.0)) {}

SimulationSample AttitudeSimulation::sampleOf(const AttitudeState& s, double t,
                                              double angleTurned) const {
  return {t,
          s,
          lyapunov(body_, controller_, s),
          errorQuaternion(s.q, controller_.desired),
          controller_.torque(s),
          lyapunovRate(controller_, s),
          angleTurned};
}

void AttitudeSimulation::step() {
  const AttitudeState& s = current_.state;
  const AttitudeState next = stepAttitude(body_, controller_, s, h_);
  // Trapezoidal rule for ∫|ω| dt.
  const double turned = current_.angleTurned + 0.5 * h_ * (s.omega.norm() + next.omega.norm());
  ++n_;
  const double previousV = current_.V;
  current_ = sampleOf(next, n_ * h_, turned);
  maxIncrease_ = std::max(maxIncrease_, current_.V - previousV);
}

double stepCount(double h, double duration) { return std::ceil(duration / h - 1e-9); }

SimulationResult simulateAttitude(const RigidBody& body, const AttitudeController& c,
                                  const AttitudeState& initial, double h, double duration) {
  AttitudeSimulation sim(body, c, initial, h);
  SimulationResult result;
  result.samples.push_back(sim.sample());
  const long steps = static_cast<long>(stepCount(h, duration));
  for (long n = 0; n < steps; ++n) {
    sim.step();
    result.samples.push_back(sim.sample());
  }
  result.angleTurned = sim.sample().angleTurned;
  result.maxLyapunovIncrease = sim.maxLyapunovIncrease();
  return result;
}

}  // namespace gimbal
