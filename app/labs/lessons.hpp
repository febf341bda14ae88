// The lessons: the lesson files' steps (lesson_file.hpp), chapter by chapter. A step sets up
// the scene, asks the lecture's guiding question and reveals the answer from the live
// readouts; until then the readouts that give the answer away stay hidden.
#pragma once

#include <string>
#include <vector>

#include "labs/lesson_file.hpp"
#include "labs/registry.hpp"

namespace gimbal::labs {

class Lessons {
 public:
  // The chapters' steps in order, each checked against `labs` (checkLessons).
  explicit Lessons(Labs& labs, std::vector<LessonChapter> chapters = builtinLessons());

  // Adds a chapter's steps after the others (a teacher's file, loaded in the browser).
  void append(LessonChapter chapter);

  int stepCount() const { return static_cast<int>(steps_.size()); }
  int step() const { return step_; }
  const Lab& stepLab() const { return *steps_[static_cast<std::size_t>(step_)].lab; }
  const LessonStepSource& current() const { return steps_[static_cast<std::size_t>(step_)].step; }
  // A step is set up and its question open (from open() or go() until close()).
  bool active() const { return active_; }
  bool revealed() const { return revealed_; }
  // Past the last step: "end of the lessons".
  bool ended() const { return ended_; }

  // Opens at the step for the state's scene: the step last shown if it belongs to that
  // scene's lab, else the lab's first step; and sets it up.
  void open(AppState& state);
  // Nothing is asked any more, so nothing stays hidden.
  void close();
  // Moves to a step and sets up its scene; whatever ran in any lab stops first.
  void go(int step, AppState& state);
  // The next step; after the last, the end of the lessons. Not yet open: open().
  void next(AppState& state);
  // The step before; from the end, the last step. Nothing before the first.
  void previous(AppState& state);
  void reveal();

  // Draws the lessons' section of the sidebar. Returns whether its controls changed the
  // state; clears `open` when the user closes it.
  bool draw(AppState& state, const ui::PanelStyle& style, bool& open);

 private:
  struct Entry {
    Lab* lab;
    LessonStepSource step;
  };

  // Each lab hides what the open question's answer is, and nothing else.
  void concealAnswers();
  bool drawIndex(AppState& state);
  // The step's prose as it reads in `state`, or what went wrong with it.
  std::string prose(const Prose& prose, const AppState& state) const;

  Labs& labs_;
  std::vector<Entry> steps_;
  int step_ = 0;
  bool active_ = false;
  bool visited_ = false;       // a step has been shown, so reopening goes on from it
  bool scrollToStep_ = false;  // set up or revealed since the last draw
  bool revealed_ = false;
  bool ended_ = false;
  std::string setUpError_;  // why the step could not be set up; empty when it was
};

}  // namespace gimbal::labs
