// What the labs that show a simulation in time share (rates, control, interpolate,
// platform). Their sections have `time` (the time shown) and `duration` (the run's length),
// in seconds; the run is computed once per setting and kept while only the time changes.
#pragma once

#include <algorithm>
#include <memory>
#include <vector>

#include "labs/lab.hpp"

namespace gimbal::labs {

// The play of a simulation's time: it runs `time` toward `end` and stops there; play
// pressed at the end starts from 0 again.
class TimePlayer {
 public:
  bool playing() const { return playing_; }
  void setPlaying(double& time, double end, bool playing) {
    playing_ = playing;
    if (playing && time >= end) time = 0.0;
  }
  // `dt` simulated seconds later.
  void step(double& time, double end, double dt) {
    if (!playing_) return;
    time = std::min(time + dt, end);
    if (time >= end) playing_ = false;
  }
  void stop() { playing_ = false; }

 private:
  bool playing_ = false;
};

// The ',' and '.' keys of a lab that shows a time: they step the time shown (`time`) by
// ∓`seconds`, within [0, `end`], and repeat while held.
std::vector<LabKey> timeStepKeys(double& (*time)(AppState&), double (*end)(const AppState&),
                                 double seconds);

// A lab whose play runs its section's time to the end of the run, at playSpeed() simulated
// seconds a second; play pressed at the end starts from 0 again.
template <class Section>
class TimedLab : public Lab {
 public:
  void setPlaying(AppState& state, bool playing) override {
    Section& s = state.section<Section>();
    player_.setPlaying(s.time, s.duration, playing);
  }
  bool playing() const override { return player_.playing(); }
  void step(AppState& state, double dt, const StepInput&) override {
    Section& s = state.section<Section>();
    player_.step(s.time, s.duration, dt * playSpeed(state));
  }
  void stop() override { player_.stop(); }
  // The run from 0 to its end, at the play's speed.
  std::vector<AppState> playFrames(const AppState& state, double fps) const override {
    const double end = state.section<Section>().duration;
    const double dt = playSpeed(state) / fps;
    std::vector<AppState> frames;
    for (std::size_t i = 0;; ++i) {
      AppState& frame = frames.emplace_back(state);
      const double t = std::min(static_cast<double>(i) * dt, end);
      frame.section<Section>().time = t;
      if (t >= end) return frames;
    }
  }

 protected:
  // Simulated seconds per second of play; 1 plays at wall-clock speed.
  virtual double playSpeed(const AppState&) const { return 1.0; }

  // The time as the parameter `snapshot --sweep time:...` sets, within [0, maxDuration].
  static Parameter timeParameter(double maxDuration) {
    return {"time", "t", [](AppState& s) -> double& { return s.section<Section>().time; }, 0.0,
            maxDuration};
  }
  // The ',' and '.' keys: the time shown, ∓`seconds`, within the run.
  static std::vector<LabKey> timeKeys(double seconds) {
    return timeStepKeys([](AppState& s) -> double& { return s.section<Section>().time; },
                        [](const AppState& s) { return s.section<Section>().duration; }, seconds);
  }

 private:
  TimePlayer player_;
};

// The run of the settings last asked for, built again only when they change (Run::matches).
template <class Run>
class LastRun {
 public:
  template <class Section>
  std::shared_ptr<const Run> of(const Section& settings) const {
    if (!run_ || !run_->matches(settings)) run_ = std::make_shared<const Run>(settings);
    return run_;
  }

 private:
  mutable std::shared_ptr<const Run> run_;
};

}  // namespace gimbal::labs
