// The labs' play/pause sweeps: a swept angle piecewise-linear through key values, with
// dwells, so a class sees the exact singular value held, not a frame that happens to pass
// near it. (The time-stepping labs' play is timed_lab.hpp's.)
#pragma once

#include <vector>

#include "labs/lab.hpp"

namespace gimbal::labs {

struct SweepKey {
  double seconds;
  double degrees;
};

// The value `seconds` into the sweep through `keys` (the last key's time is the period:
// it repeats).
double sweepValue(const std::vector<SweepKey>& keys, double seconds);

// One period of the sweep through `keys` applied to `field` of `state`, at `fps` frames a
// second: the frames of Lab::playFrames.
std::vector<AppState> sweepFrames(const AppState& state, const std::vector<SweepKey>& keys,
                                  double& (*field)(AppState&), double fps);

// The clock of a lab's sweep: it starts at 0 each time play begins.
class SweepClock {
 public:
  bool playing() const { return playing_; }
  void setPlaying(bool playing) {
    playing_ = playing;
    seconds_ = 0.0;
  }
  // The sweep's time after `dt` more seconds.
  double advance(double dt) { return seconds_ += dt; }

 private:
  bool playing_ = false;
  double seconds_ = 0.0;
};

}  // namespace gimbal::labs
