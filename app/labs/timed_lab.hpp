// What the labs that show a simulation in time share (rates, control, interpolate,
// platform). Their sections have `time` (the time shown) and `duration` (the run's length),
// in seconds; the run is computed once per setting and kept while only the time changes.
#pragma once

#include <memory>
#include <vector>

#include "labs/lab.hpp"
#include "labs/sweep.hpp"

namespace gimbal::labs {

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
