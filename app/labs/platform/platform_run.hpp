// The platform lab's core model: one run of core/platform's simulation for the state's
// settings, every step kept, with the plots' series and the readouts' running figures (the
// largest gimbal rate so far, the time past 70° and 85°) derived once. A frame at time t shows
// the sample after stepCount(h, t) steps: a fresh run to t, bit for bit.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "core/platform.hpp"
#include "labs/platform/platform_state.hpp"

namespace gimbal::labs::platform {

inline constexpr double kStep = 0.01;  // s
inline constexpr double kMinDuration = 1.0, kMaxDuration = 120.0;
inline constexpr double kMaxRateDegPerS = 90.0;
inline constexpr double kMinServoLimit = 1.0, kMaxServoLimit = 360.0;  // °/s

// The core's settings of the state's path, with its servo limit.
PlatformSettings settingsOf(const PlatformState& s);
// "pitch-over", "barrel-roll", "tumble", "rates": the state file's words.
const char* pathName(PlatformPath path);

class PlatformRun {
 public:
  explicit PlatformRun(const PlatformState& state);

  // Whether this run is the one of `state` (the time shown and the view aside).
  bool matches(const PlatformState& state) const;

  std::size_t indexAt(double t) const;
  const PlatformSample& sample(std::size_t i) const { return samples_[i]; }
  std::size_t size() const { return samples_.size(); }

  // The plots' series, one value per sample: angles in degrees, rates' magnitudes in °/s
  // (NaN where they do not exist: the three gimbals at lock).
  std::vector<double> time;
  std::vector<double> middleDeg;                // the three-gimbal middle angle's |β|
  std::array<std::vector<double>, 3> threeDeg;  // inner, middle, outer
  std::array<std::vector<double>, 3> threeRateDeg;
  std::array<std::vector<double>, 4> fourDeg;  // outer roll, pitch, inner roll, azimuth
  std::array<std::vector<double>, 4> fourRateDeg;
  // Running figures up to each sample.
  std::vector<double> largestThreeRateDeg, largestFourRateDeg;
  std::vector<double> past70, past85;  // seconds with the middle angle past each

 private:
  PlatformState settings_;
  std::vector<PlatformSample> samples_;
};

// What a frame shows.
struct PlatformModel {
  PlatformState state;
  std::shared_ptr<const PlatformRun> run;
  std::size_t index = 0;

  const PlatformSample& now() const { return run->sample(index); }
};

}  // namespace gimbal::labs::platform
