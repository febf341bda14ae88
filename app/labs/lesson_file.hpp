// Lesson files (docs/lessons.md): a chapter of lesson steps in TOML, as a teacher writes
// them. The shipped chapters are assets/lessons/*.toml, compiled into the executable; a
// teacher's own load from disk (`window --lessons FILE`). A step names its lab, the state it
// starts from (a preset and state-file keys on top), its question and answer as prose with
// placeholders for the lab's readouts (readout.hpp), and the readouts it conceals until the
// answer is revealed.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "labs/lesson_prose.hpp"
#include "labs/registry.hpp"

namespace gimbal::labs {

// Prose from the file and the line its text starts on.
struct ProseSource {
  std::string text;
  int line = 0;
  Prose prose;
};

// One paragraph of an answer: shown when its condition holds (always, without one).
struct AnswerParagraph {
  ProseSource prose;
  std::string when;  // as written; empty: always
  Condition condition;
  bool warning = false;  // style = "warning": in the colour of a failed expectation
};

// A named second state: the live state with these state-file keys on top.
struct NamedState {
  std::string name;
  std::string json;
  int line = 0;
};

struct LessonStepSource {
  std::string chapter;
  std::string title;
  std::string lab;
  int line = 0;        // of its [[step]]
  std::string preset;  // may be empty
  std::string setupJson = "{}";
  int setupLine = 0;
  std::vector<NamedState> at;
  std::string activity;  // the lab's (Lab::lessonActivities), or empty
  int activityLine = 0;
  ProseSource question;
  ProseSource live;  // shown with the question; may be empty
  std::vector<AnswerParagraph> answer;
  std::vector<std::string> conceal;
  int concealLine = 0;
};

struct LessonChapter {
  std::string file;  // as messages name it
  std::string title;
  std::vector<LessonStepSource> steps;
};

// What parsing a file found: its chapter, and "FILE:LINE: message" for each thing wrong with
// its TOML or its keys (nothing is checked against the labs yet).
struct ParsedLessons {
  LessonChapter chapter;
  std::vector<std::string> errors;
  std::vector<bool> stepClean;  // per step: whether it parsed without an error
};
ParsedLessons parseLessonFile(std::string_view text, const std::string& file);

// Every error of a parsed chapter against `labs`, "FILE:LINE: message": unknown labs,
// presets, activities and readouts, setups the state file refuses, formats that do not fit
// the value, a question that shows what the step conceals. Sets each step up to evaluate it.
std::vector<std::string> checkLessons(const LessonChapter& chapter, Labs& labs);

// The shipped chapters, in order (assets/lessons/, by file name).
std::vector<LessonChapter> builtinLessons();
// A teacher's file: its chapter, or LessonFileError with every error, one a line.
struct LessonFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
LessonChapter loadLessonFile(const std::string& path, Labs& labs);
// The same for a file's text (the browser's file picker and links); `file` names it.
LessonChapter readLessonText(const std::string& text, const std::string& file, Labs& labs);

// Sets the step up in `state`: its lab's section at its defaults, the preset, the step's
// keys, the lab's own camera; then its activity. Throws StateError.
void setUpStep(const LessonStepSource& step, Labs& labs, AppState& state);

// The prose with every placeholder's value: a readout in `live`, or in one of the step's
// named states on top of `live`. Throws std::invalid_argument naming an unknown readout or
// state, or for a format that does not fit its value.
std::string renderStepProse(const LessonStepSource& step, const Prose& prose, const Lab& lab,
                            const AppState& live, const Labs& labs);
// The answer as it reads in `live`: the paragraphs whose conditions hold, rendered.
struct AnswerText {
  std::string text;
  bool warning = false;
};
std::vector<AnswerText> renderAnswer(const LessonStepSource& step, const Lab& lab,
                                     const AppState& live, const Labs& labs);
// What the step's conceal list hides, as its lab's flags.
Readouts concealedFlags(const LessonStepSource& step, const Lab& lab);

}  // namespace gimbal::labs
