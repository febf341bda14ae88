// The lessons panel: short steps that set up the scene, ask the lecture's guiding question
// and reveal the answer from the live model's numbers (core/), for the gunner's mount, the
// try-to-aim exercise, Euler angles at gimbal lock and Euler parameters.
#pragma once

#include <imgui.h>

#include "state.hpp"
#include "ui/aim_exercise.hpp"

namespace gimbal::ui {

class Lessons {
 public:
  int stepCount() const;

  // Moves to a step and sets up its scene (and the exercise, for try-to-aim).
  void go(int step, AppState& state, AimExercise& exercise);
  void next(AppState& state, AimExercise& exercise) { go(step_ + 1, state, exercise); }
  void previous(AppState& state, AimExercise& exercise) { go(step_ - 1, state, exercise); }
  void reveal() { revealed_ = true; }

  // The auto-gunner of the try-to-aim step: the gun steers toward the target by itself,
  // as fast as the limits allow, so a class can watch where even perfect aim fails.
  bool autoGunner = false;

  // Draws the panel at the bottom-left corner; returns whether its controls changed the
  // state or the exercise.
  bool draw(AppState& state, AimExercise& exercise, ImFont* bigFont, bool& open);

 private:
  int step_ = 0;
  bool revealed_ = false;
  double togetherDeg_ = 0.0;  // the "α and γ together" slider's last value
};

}  // namespace gimbal::ui
