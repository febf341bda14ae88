#include "labs/platform/platform_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "labs/platform/platform_state.hpp"

namespace gimbal::labs::platform {

namespace {

bool sameRun(const PlatformState& a, const PlatformState& b) {
  return a.path == b.path && a.ratesDegPerS == b.ratesDegPerS &&
         a.servoLimitDegPerS == b.servoLimitDegPerS && a.duration == b.duration;
}

}  // namespace

PlatformSettings settingsOf(const PlatformState& s) {
  PlatformSettings settings = s.path == PlatformPath::Rates
                                  ? constantRates(s.ratesDegPerS * deg2rad(1.0))
                                  : vehiclePaths()[static_cast<std::size_t>(s.path)].settings;
  settings.step = kStep;
  settings.servoLimit = deg2rad(s.servoLimitDegPerS);
  return settings;
}

const char* pathName(PlatformPath path) {
  return path == PlatformPath::Rates ? "rates"
                                     : vehiclePaths()[static_cast<std::size_t>(path)].name;
}

PlatformRun::PlatformRun(const PlatformState& state) : settings_(state) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double steps = stepCount(kStep, state.duration);
  PlatformSimulation sim(settingsOf(state));
  double largestThree = 0.0, largestFour = 0.0, t70 = 0.0, t85 = 0.0;
  for (long n = 0; n <= static_cast<long>(steps); ++n) {
    if (n > 0) sim.step();
    const PlatformSample& s = sim.sample();
    samples_.push_back(s);
    time.push_back(s.t);
    const double middle = rad2deg(s.middle);
    middleDeg.push_back(middle);
    if (n > 0 && middle > kLampDeg) t70 += kStep;
    if (n > 0 && middle > kCoarseAlignDeg) t85 += kStep;
    past70.push_back(t70);
    past85.push_back(t85);
    for (std::size_t i = 0; i < 3; ++i) {
      threeDeg[i].push_back(rad2deg(s.three[static_cast<int>(i)]));
      threeRateDeg[i].push_back(
          s.threeRates ? rad2deg(std::abs((*s.threeRates)[static_cast<int>(i)])) : nan);
    }
    for (std::size_t i = 0; i < 4; ++i) {
      fourDeg[i].push_back(rad2deg(s.four[static_cast<int>(i)]));
      fourRateDeg[i].push_back(s.fourRates ? rad2deg(std::abs((*s.fourRates)[static_cast<int>(i)]))
                                           : nan);
    }
    if (s.threeRates)
      largestThree = std::max(largestThree, rad2deg(s.threeRates->cwiseAbs().maxCoeff()));
    if (s.fourRates)
      largestFour = std::max(largestFour, rad2deg(s.fourRates->cwiseAbs().maxCoeff()));
    largestThreeRateDeg.push_back(largestThree);
    largestFourRateDeg.push_back(largestFour);
  }
}

bool PlatformRun::matches(const PlatformState& s) const { return sameRun(s, settings_); }

std::size_t PlatformRun::indexAt(double t) const {
  return static_cast<std::size_t>(
      std::clamp(stepCount(kStep, t), 0.0, static_cast<double>(samples_.size() - 1)));
}

}  // namespace gimbal::labs::platform
