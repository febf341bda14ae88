#include "cli/lessons_command.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli/errors.hpp"
#include "cli/lesson_chapters.hpp"
#include "cli/output.hpp"
#include "labs/state_file.hpp"
#include "text/printable.hpp"

namespace gimbal::cli {

namespace {

struct Options {
  std::vector<std::string> files;
  bool answers = false;
  bool markdown = false;
  std::string lab;
};

// Writes the file's errors to stderr, one a line, each "FILE:LINE: message" as compilers
// write them; returns how many.
std::size_t reportErrors(const labs::LessonFileError& e) {
  const std::string text = e.what();
  std::size_t count = 0;
  for (std::size_t start = 0; start <= text.size(); ++count) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::cerr << printable(text.substr(start, end - start)) << '\n';
    start = end + 1;
  }
  return count;
}

std::string errorCount(const char* what, std::size_t errors) {
  return std::string(what) + ": " + std::to_string(errors) + (errors == 1 ? " error" : " errors") +
         " in the lesson files";
}

void runCheck(const Options& opt) {
  std::size_t errors = 0;
  for (const std::string& file : opt.files) {
    labs::Labs labs;
    try {
      labs::loadLessonFile(file, labs);
      print(file + ": ok\n");
    } catch (const labs::LessonFileError& e) {
      errors += reportErrors(e);
    }
  }
  if (errors) throw UsageError(errorCount("lessons check", errors));
}

// Each step's question, and with `answers` its answer as it reads once the step is set up.
void runPrint(const Options& opt) {
  const std::vector<labs::LessonChapter> chapters = lessonChapters(opt.files, !opt.files.empty());
  labs::Labs labs;
  int number = 0;
  std::string text;
  for (const labs::LessonChapter& chapter : chapters) {
    if (opt.markdown) {
      text += "## " + chapter.title + "\n\n";
    } else {
      text += chapter.title + "\n" + std::string(chapter.title.size(), '=') + "\n\n";
    }
    for (const labs::LessonStepSource& step : chapter.steps) {
      ++number;
      AppState state;
      labs::setUpStep(step, labs, state);
      const labs::Lab& lab = labs.of(step.lab);
      const std::string heading = std::to_string(number) + ". " + step.title;
      text += (opt.markdown ? "### " + heading : heading) + "\n\n";
      text += labs::renderStepProse(step, step.question.prose, lab, state, labs) + "\n\n";
      if (!opt.answers) continue;
      for (const labs::AnswerText& p : labs::renderAnswer(step, lab, state, labs)) {
        text += (opt.markdown ? "> " : "    ") + p.text + (opt.markdown ? "\n>\n" : "\n\n");
      }
      if (opt.markdown) text.erase(text.size() - 2) += "\n";
    }
  }
  print(text);
}

void runReadouts(const Options& opt) {
  labs::Labs labs;
  if (!opt.lab.empty() && !labs.named(opt.lab)) {
    throw UsageError("lessons readouts: no lab \"" + opt.lab + "\"; the labs: " + labs.namesText());
  }
  std::string text;
  for (const auto& lab : labs.all()) {
    if (!opt.lab.empty() && opt.lab != lab->name()) continue;
    AppState state;
    state.lab = lab->name();
    text += std::string(lab->name()) + " (" + lab->title() + "), at its defaults:\n";
    for (const labs::Readout& r : lab->readouts()) {
      const std::string value = labs::formatReadout(r.value(state), {});
      text += "  " + r.name + " = " + value + (r.unit.empty() ? "" : " " + r.unit) + "\n      " +
              r.meaning + (r.drawnAs ? "" : " (cannot be concealed)") + "\n";
    }
    for (const labs::LessonActivity& a : lab->lessonActivities()) {
      text += "  activity \"" + a.name + "\": " + a.description + "\n";
    }
  }
  print(text);
}

}  // namespace

std::vector<labs::LessonChapter> lessonChapters(const std::vector<std::string>& files,
                                                bool filesOnly) {
  std::vector<labs::LessonChapter> chapters;
  if (!filesOnly) chapters = labs::builtinLessons();
  std::size_t errors = 0;
  for (const std::string& file : files) {
    labs::Labs labs;
    try {
      chapters.push_back(labs::loadLessonFile(file, labs));
    } catch (const labs::LessonFileError& e) {
      errors += reportErrors(e);
    }
  }
  if (errors) throw UsageError(errorCount("--lessons", errors));
  return chapters;
}

void addLessonsCommand(CLI::App& app) {
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "lessons", "Check and print lesson files, and list the readouts they can use.");
  cmd->require_subcommand(1);
  CLI::App* check = cmd->add_subcommand(
      "check", "Check lesson files: every key, lab, preset, readout and format (exit 2 if not)");
  check->add_option("files", opt->files, "the lesson files (TOML)")->required();
  check->callback([opt] { runCheck(*opt); });
  CLI::App* printCmd = cmd->add_subcommand(
      "print", "Print every step's question (a worksheet), with --answers the answers too");
  printCmd->add_option("files", opt->files, "lesson files (default: the built-in lessons)");
  printCmd->add_flag("--answers", opt->answers,
                     "each answer with its numbers, as it reads once its step is set up");
  printCmd->add_flag("--markdown", opt->markdown, "Markdown instead of plain text");
  printCmd->callback([opt] { runPrint(*opt); });
  CLI::App* readouts = cmd->add_subcommand(
      "readouts", "List each lab's readouts: name, value at the lab's defaults, meaning");
  readouts->add_option("lab", opt->lab, "only this lab's");
  readouts->callback([opt] { runReadouts(*opt); });
  cmd->footer(R"(The lesson file format: docs/lessons.md.

EXAMPLES
  gimbal-lab lessons check my-lessons.toml
  gimbal-lab lessons print --answers --markdown > answer-key.md
  gimbal-lab lessons readouts gunner
  gimbal-lab window --lessons my-lessons.toml)");
}

}  // namespace gimbal::cli
