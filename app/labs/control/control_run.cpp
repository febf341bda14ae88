#include "labs/control/control_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "labs/control/control_state.hpp"

namespace gimbal::labs::control {

namespace {

// Whether two states give the same run: every setting but the time shown and compare.
bool sameRun(const ControlState& a, const ControlState& b) {
  return a.inertia == b.inertia && a.k == b.k && a.kdDiagonal() == b.kdDiagonal() &&
         a.start.axis == b.start.axis && a.start.angleDeg == b.start.angleDeg &&
         a.startRates == b.startRates && a.desired.axis == b.desired.axis &&
         a.desired.angleDeg == b.desired.angleDeg && a.h == b.h && a.duration == b.duration;
}

// dV/dt from the samples alone, to set beside the core's −ωᵀK_dω.
std::vector<double> centralDifferences(const std::vector<double>& v, double h) {
  const std::size_t n = v.size();
  std::vector<double> d(n, 0.0);
  if (n < 2) return d;
  d.front() = (v[1] - v[0]) / h;
  d.back() = (v[n - 1] - v[n - 2]) / h;
  for (std::size_t i = 1; i + 1 < n; ++i) d[i] = (v[i + 1] - v[i - 1]) / (2 * h);
  return d;
}

}  // namespace

EulerParams attitudeOf(const AxisAngleDeg& a) {
  return EulerParams::fromAxisAngle(a.axis, deg2rad(a.angleDeg));
}

AttitudeController controllerOf(const ControlState& s, ControlLaw law) {
  AttitudeController c;
  c.Kd = s.kdDiagonal().asDiagonal();
  c.k = s.k;
  c.useSignEta = law == ControlLaw::SignEta;
  c.desired = attitudeOf(s.desired);
  return c;
}

RigidBody bodyOf(const ControlState& s) {
  RigidBody body;
  body.inertia = s.inertia.asDiagonal();
  return body;
}

AttitudeState startOf(const ControlState& s) { return {attitudeOf(s.start), s.startRates}; }

double longestStableStep(const ControlState& s) {
  double longest = std::numeric_limits<double>::infinity();
  for (ControlLaw law : {ControlLaw::Plain, ControlLaw::SignEta}) {
    longest =
        std::min(longest, gimbal::longestStableStep(bodyOf(s), controllerOf(s, law), startOf(s)));
  }
  return longest;
}

RemainingTurn remainingTurn(const AttitudeController& c, const EulerParams& qe) {
  const double sign = targetEta(c, qe);
  const double s = qe.eps.norm();
  if (s == 0.0) return {Eigen::Vector3d::UnitX(), sign * qe.eta > 0.0 ? 0.0 : 2 * kPi};
  return {sign * qe.eps / s, 2 * std::atan2(s, sign * qe.eta)};
}

std::size_t ControlRun::indexAt(double t) const {
  const double steps = stepCount(h, t);
  return static_cast<std::size_t>(std::clamp(steps, 0.0, static_cast<double>(time.size() - 1)));
}

std::optional<double> ControlRun::settledFrom(double toleranceDeg) const {
  if (toGoDeg.back() > toleranceDeg) return std::nullopt;
  std::size_t i = toGoDeg.size() - 1;
  while (i > 0 && toGoDeg[i - 1] <= toleranceDeg) --i;
  return time[i];
}

std::shared_ptr<const ControlRun> simulateRun(const ControlState& s, ControlLaw law) {
  auto run = std::make_shared<ControlRun>();
  run->law = law;
  run->h = s.h;
  run->controller = controllerOf(s, law);
  const RigidBody body = bodyOf(s);
  run->result = simulateAttitude(body, run->controller, startOf(s), s.h, s.duration);
  for (const SimulationSample& sample : run->result.samples) {
    const Eigen::Vector3d& w = sample.state.omega;
    const double kinetic = 0.5 * w.dot(body.inertia * w);
    run->time.push_back(sample.t);
    run->V.push_back(sample.V);
    run->kinetic.push_back(kinetic);
    run->potential.push_back(sample.V - kinetic);
    run->Vdot.push_back(sample.Vdot);
    run->eta.push_back(sample.qe.eta);
    run->turnedDeg.push_back(rad2deg(sample.angleTurned));
    run->toGoDeg.push_back(rad2deg(remainingTurn(run->controller, sample.qe).angle));
  }
  run->VdotDifference = centralDifferences(run->V, s.h);
  for (std::size_t i = 0; i < run->Vdot.size(); ++i) {
    run->largestVdotGap =
        std::max(run->largestVdotGap, std::abs(run->VdotDifference[i] - run->Vdot[i]));
  }
  return run;
}

std::shared_ptr<const ControlRun> RunCache::run(const ControlState& s, ControlLaw law) {
  auto found = std::find_if(entries_.begin(), entries_.end(),
                            [&](const Entry& e) { return e.law == law && sameRun(e.settings, s); });
  if (found == entries_.end()) {
    if (entries_.size() == kEntries) entries_.pop_back();
    found = entries_.insert(entries_.end(), Entry{s, law, simulateRun(s, law)});
  }
  std::rotate(entries_.begin(), found, found + 1);
  return entries_.front().run;
}

ControlLaw otherLaw(ControlLaw law) {
  return law == ControlLaw::Plain ? ControlLaw::SignEta : ControlLaw::Plain;
}

const char* lawName(ControlLaw law) { return law == ControlLaw::Plain ? "plain" : "sign-eta"; }

const char* lawFormula(ControlLaw law) {
  return law == ControlLaw::Plain ? "u = −K_d ω − k ε_e" : "u = −K_d ω − k·sign(η_e)·ε_e";
}

}  // namespace gimbal::labs::control
