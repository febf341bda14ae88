#include "labs/sweep.hpp"

#include <cmath>

namespace gimbal::labs {

double sweepValue(const std::vector<SweepKey>& keys, double seconds) {
  const double period = keys.back().seconds;
  const double t = std::fmod(std::fmod(seconds, period) + period, period);
  for (std::size_t i = 1; i < keys.size(); ++i) {
    if (t <= keys[i].seconds) {
      const SweepKey& a = keys[i - 1];
      const SweepKey& b = keys[i];
      return a.degrees + (b.degrees - a.degrees) * (t - a.seconds) / (b.seconds - a.seconds);
    }
  }
  return keys.back().degrees;
}

std::vector<AppState> sweepFrames(const AppState& state, const std::vector<SweepKey>& keys,
                                  double& (*field)(AppState&), double fps) {
  const double period = keys.back().seconds;
  const auto count = static_cast<std::size_t>(std::ceil(period * fps - 1e-9));
  std::vector<AppState> frames(count, state);
  for (std::size_t i = 0; i < count; ++i) {
    field(frames[i]) = sweepValue(keys, static_cast<double>(i) / fps);
  }
  return frames;
}

}  // namespace gimbal::labs
