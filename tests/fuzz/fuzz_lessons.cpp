// The lesson-file reader and checker. Invariants: parsing never crashes nor throws; every
// error is one line of printable text naming the file; a file that parses and checks clean
// sets every step up and renders every question and answer without an exception and with
// no placeholder left.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "labs/lesson_file.hpp"
#include "text/printable.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gimbal;
  static labs::Labs labs;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const labs::ParsedLessons parsed = labs::parseLessonFile(text, "f.toml");
  std::vector<std::string> errors = parsed.errors;
  if (errors.empty()) errors = labs::checkLessons(parsed.chapter, labs);
  for (const std::string& e : errors) {
    if (e.rfind("f.toml:", 0) != 0 || printable(e) != e) std::abort();
  }
  if (!errors.empty()) return 0;
  for (const labs::LessonStepSource& step : parsed.chapter.steps) {
    AppState state;
    labs::setUpStep(step, labs, state);  // throws only for a step check let through: a bug
    const labs::Lab& lab = labs.of(step.lab);
    labs::renderStepProse(step, step.question.prose, lab, state, labs);
    labs::renderStepProse(step, step.live.prose, lab, state, labs);
    labs::renderAnswer(step, lab, state, labs);
  }
  return 0;
}
