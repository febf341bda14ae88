// A built-in lesson step set up by its title, as the lessons panel sets it up.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "labs/lesson_file.hpp"
#include "labs/state_file.hpp"

namespace gimbal::test {

inline AppState lessonStepState(const std::string& title) {
  labs::Labs labs;
  AppState s;
  for (const labs::LessonChapter& chapter : labs::builtinLessons()) {
    for (const labs::LessonStepSource& step : chapter.steps) {
      if (step.title != title) continue;
      labs::setUpStep(step, labs, s);
      EXPECT_NO_THROW(labs::validateState(s)) << title;
      return s;
    }
  }
  ADD_FAILURE() << "no lesson step " << title;
  return s;
}

}  // namespace gimbal::test
