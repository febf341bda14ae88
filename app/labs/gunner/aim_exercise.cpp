#include "labs/gunner/aim_exercise.hpp"

#include <Eigen/Geometry>
#include <algorithm>

#include "core/euler.hpp"
#include "core/mount.hpp"
#include "labs/gunner/gunner_state.hpp"

namespace gimbal::labs::gunner {

namespace {

constexpr double kStartElevationDeg = 15.0;

// The signed difference b − a of two angles in degrees, in (−180°, 180°].
double angleDifference(double a, double b) { return rad2deg(wrapAngle(deg2rad(b - a))); }

double elevationOf(const Eigen::Vector3d& d) {
  return rad2deg(std::asin(std::clamp(d.normalized().z(), -1.0, 1.0)));
}

}  // namespace

double AimExercise::halfTrack() const {
  // The path starts and ends where the target is kStartElevationDeg above the horizon
  // (altitude 1, distance 1/tan 15° ≈ 3.7 away); the sideways offset shortens the track.
  const double reach = 1.0 / std::tan(deg2rad(kStartElevationDeg));
  const double y = lateralOffset();
  return std::sqrt(std::max(reach * reach - y * y, 0.0));
}

double AimExercise::lateralOffset() const {
  const double pass = std::clamp(settings.passElevationDeg, kStartElevationDeg, 90.0);
  return pass >= 90.0 ? 0.0 : 1.0 / std::tan(deg2rad(pass));
}

double AimExercise::speed() const { return 2.0 * halfTrack() / settings.crossingSeconds; }

Eigen::Vector3d AimExercise::targetDirection(double t) const {
  const double x = -halfTrack() + speed() * t;
  return Eigen::Vector3d(x, lateralOffset(), 1.0).normalized();
}

double AimExercise::requiredAzimuthRate(double t) const {
  const double x = -halfTrack() + speed() * t;
  const double y = lateralOffset();
  const double r2 = x * x + y * y;
  if (r2 == 0.0) return std::numeric_limits<double>::infinity();
  // d/dt atan2(y, x) with y fixed and dx/dt = speed.
  return rad2deg(-y * speed() / r2);
}

double AimExercise::overLimitElevationDeg() const {
  const double y = lateralOffset();
  if (y == 0.0) return 90.0;  // straight overhead: no rate at all until the 180° jump
  const double limit = deg2rad(settings.ringRateLimitDegPerS);
  // The peak, v/y, is at the pass's highest point.
  if (speed() / y <= limit) return std::nan("");
  const double e = rad2deg(std::atan(std::sqrt(limit / (speed() * y))));
  return std::max(e, kStartElevationDeg);
}

double AimExercise::perfectGunnerLossElevationDeg(double dt) const {
  AimExercise pass;
  pass.settings = settings;
  GunnerState s;
  pass.start(s);
  while (pass.running() && !pass.everLost()) {
    pass.step(dt, {true, 0.0, 0.0, s.target.azimuthDeg, s.target.elevationDeg}, s);
  }
  return pass.firstLostElevationDeg();
}

void AimExercise::setUp(GunnerState& state) {
  set_ = true;
  running_ = false;
  time_ = 0.0;
  peakRequiredRate_ = 0.0;
  firstLostElevationDeg_ = std::numeric_limits<double>::quiet_NaN();
  firstLostTime_ = 0.0;
  lostSeconds_ = 0.0;
  ringRate_ = 0.0;
  const AimSolution aim = aimAt(targetDirection(0.0));
  state.target.show = true;
  state.azimuthDeg = rad2deg(aim.mount.azimuth);
  state.elevationDeg = rad2deg(aim.mount.elevation);
  state.target.azimuthDeg = state.azimuthDeg;
  state.target.elevationDeg = state.elevationDeg;
  measure(state);
}

void AimExercise::start(GunnerState& state) {
  setUp(state);
  play();
}

void AimExercise::stop() {
  set_ = false;
  running_ = false;
}

void AimExercise::step(double dt, const AimCommand& command, GunnerState& state) {
  if (!running_ || dt <= 0.0) return;
  const double before = time_;
  time_ = std::min(time_ + dt, settings.crossingSeconds);
  // The required rate peaks where the path passes closest to the zenith, halfway; a frame
  // that steps over that instant must still see the peak (infinite for a pass overhead).
  const double middle = 0.5 * settings.crossingSeconds;
  if (before < middle && time_ >= middle) {
    const double y = lateralOffset();
    peakRequiredRate_ = y == 0.0 ? std::numeric_limits<double>::infinity()
                                 : std::max(peakRequiredRate_, rad2deg(speed() / y));
  }
  const AimSolution target = aimAt(targetDirection(time_), deg2rad(state.target.azimuthDeg));
  state.target.azimuthDeg = rad2deg(target.mount.azimuth);
  state.target.elevationDeg = rad2deg(target.mount.elevation);

  const double maxAz = settings.ringRateLimitDegPerS * dt;
  const double maxEl = settings.elevationRateLimitDegPerS * dt;
  double dAz, dEl;
  if (command.pointAt) {
    dAz = std::clamp(angleDifference(state.azimuthDeg, command.azimuthDeg), -maxAz, maxAz);
    dEl = std::clamp(command.elevationDeg - state.elevationDeg, -maxEl, maxEl);
  } else {
    dAz = std::clamp(command.azimuthSign, -1.0, 1.0) * maxAz;
    dEl = std::clamp(command.elevationSign, -1.0, 1.0) * maxEl;
  }
  state.azimuthDeg = rad2deg(wrapAngle(deg2rad(state.azimuthDeg + dAz)));
  state.elevationDeg = std::clamp(state.elevationDeg + dEl, -90.0, 90.0);
  ringRate_ = dAz / dt;
  measure(state);
  if (lost()) lostSeconds_ += time_ - before;
  if (finished()) {
    running_ = false;
    state.target.show = false;
  }
}

void AimExercise::measure(const GunnerState& state) {
  const double required = std::abs(requiredAzimuthRate(time_));
  peakRequiredRate_ = std::max(peakRequiredRate_, required);
  const Eigen::Vector3d gun =
      GunnerMount{deg2rad(state.azimuthDeg), deg2rad(state.elevationDeg)}.lineOfSight();
  const Eigen::Vector3d target = targetDirection(time_);
  errorDeg_ = rad2deg(std::atan2(gun.cross(target).norm(), gun.dot(target)));
  if (!everLost() && lost()) {
    firstLostElevationDeg_ = elevationOf(target);
    firstLostTime_ = time_;
  }
}

double SideSlide::offsetDeg(double t) const {
  const double a = amplitudeDeg;
  const double p = std::fmod(speedDegPerS * t, 4.0 * a);  // one period is 4a of travel
  return p < a ? p : p < 3.0 * a ? 2.0 * a - p : p - 4.0 * a;
}

Eigen::Vector3d SideSlide::direction(double azimuth, double elevation, double t) const {
  const GunnerMount gun{azimuth, elevation};
  const Eigen::Vector3d d = gun.lineOfSight();
  // ∂d/∂e is a unit vector square to d; turning d about it moves the aim sideways only.
  const Eigen::Vector3d up = gun.jacobian().col(1).normalized();
  const double s = deg2rad(offsetDeg(t));
  return std::cos(s) * d + std::sin(s) * up.cross(d);
}

}  // namespace gimbal::labs::gunner
