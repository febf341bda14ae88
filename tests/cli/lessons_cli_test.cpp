// `gimbal-lab lessons` run as a real process: the shipped files check clean (what CI runs),
// a teacher's mistakes come back as FILE:LINE with status 2 and nothing on stdout, the
// worksheet and the answer key print every step, and `window --lessons` refuses a bad file
// before it opens a window.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace gimbal::test {
namespace {

#define EXPECT_SAYS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

std::vector<std::string> shippedFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(LESSONS_DIR)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path().string());
  }
  return files;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(LessonsCheck, TheShippedFilesAreClean) {
  std::vector<std::string> args = {"lessons", "check"};
  const std::vector<std::string> files = shippedFiles();
  ASSERT_EQ(files.size(), 8u);
  args.insert(args.end(), files.begin(), files.end());
  const CommandResult r = runCommand(GIMBAL_LAB_EXE, args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  for (const std::string& f : files) EXPECT_SAYS(r.out, f + ": ok");
}

TEST(LessonsCheck, EveryErrorOfEveryFileIsALineAndTheStatusIsTwo) {
  const std::string bad = writeFile("gimbal-lab-bad-lessons.toml", R"(chapter = "Mine"
lab = "gunner"

[[step]]
title = "One"
question = "At {elevaton:.1f}°?"
answer = "A"

[[step]]
title = "Two"
question = "Q"
answer = "{elevation:.1q}"
)");
  const CommandResult r = runCommand(GIMBAL_LAB_EXE, {"lessons", "check", bad});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_SAYS(r.err, bad + ":6: the question: the gunner lab has no readout \"elevaton\"");
  EXPECT_SAYS(r.err, bad + ":12: answer: \".1q\" is not a format");
  EXPECT_SAYS(r.err, "gimbal-lab: lessons check: 2 errors in the lesson files\n");
  EXPECT_EQ(r.out, "");
  const CommandResult missing =
      runCommand(GIMBAL_LAB_EXE, {"lessons", "check", "/nonexistent/my.toml"});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_SAYS(missing.err, "/nonexistent/my.toml: cannot read the file");
  // The window refuses it before looking for a display.
  const CommandResult window = runCommand(GIMBAL_LAB_EXE, {"window", "--lessons", bad});
  EXPECT_EQ(window.exitCode, 2);
  EXPECT_SAYS(window.err, bad + ":6:");
  EXPECT_SAYS(window.err, "gimbal-lab: --lessons: 2 errors in the lesson files");
  std::filesystem::remove(bad);
}

TEST(LessonsPrint, TheWorksheetHasEveryQuestionAndNoAnswerTheKeyHasBoth) {
  const CommandResult sheet = runCommand(GIMBAL_LAB_EXE, {"lessons", "print"});
  ASSERT_EQ(sheet.exitCode, 0) << sheet.err;
  EXPECT_SAYS(sheet.out, "Gunner's mount\n==============\n\n1. 25° or 80°?\n\n");
  EXPECT_SAYS(sheet.out, "28. A slow outer roll");
  EXPECT_EQ(sheet.out.find("Effective DOF = 1"), std::string::npos);
  const CommandResult key =
      runCommand(GIMBAL_LAB_EXE, {"lessons", "print", "--answers", "--markdown"});
  ASSERT_EQ(key.exitCode, 0) << key.err;
  EXPECT_SAYS(key.out, "## Gunner's mount\n\n### 1. 25° or 80°?\n\n");
  EXPECT_SAYS(key.out, "> Effective DOF = 1 at e = 90.0°");
  EXPECT_SAYS(key.out, "### 28. A slow outer roll");
  EXPECT_EQ(key.out.find("{"), std::string::npos) << "a placeholder left unfilled";
}

TEST(LessonsReadouts, ListsALabsReadoutsWithTheirValuesAndActivities) {
  const CommandResult r = runCommand(GIMBAL_LAB_EXE, {"lessons", "readouts", "gunner"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_SAYS(r.out, "gunner (Gunner's mount), at its defaults:\n");
  EXPECT_SAYS(r.out, "  ring_rate_factor = 1.10338\n");  // 1/cos 25°
  EXPECT_SAYS(r.out, "activity \"aim-pass\"");
  EXPECT_EQ(r.out.find("control ("), std::string::npos);
  const CommandResult unknown = runCommand(GIMBAL_LAB_EXE, {"lessons", "readouts", "gunr"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_SAYS(unknown.err, "no lab \"gunr\"");
}

}  // namespace
}  // namespace gimbal::test
