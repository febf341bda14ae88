// Lesson files (docs/lessons.md): readouts formatted as the prose asks, placeholders and
// conditions parsed, every mistake a teacher can make reported as FILE:LINE, and the shipped
// files clean, the same on disk as compiled in.
#include "labs/lesson_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "labs/state_file.hpp"
#include "lessons_data.hpp"

namespace gimbal::labs {
namespace {

std::string formatted(const ReadoutValue& value, const char* spec) {
  const std::optional<ReadoutFormat> format = parseReadoutFormat(spec);
  EXPECT_TRUE(format) << spec;
  return format ? formatReadout(value, *format) : "";
}

TEST(ReadoutFormat, PrintsAsPrintfWouldWithoutANegativeZero) {
  EXPECT_EQ(formatted(1.103378, ".2f"), "1.10");
  EXPECT_EQ(formatted(1.103378, "+.1f"), "+1.1");
  EXPECT_EQ(formatted(6.123e-17, ".3g"), "6.12e-17");
  EXPECT_EQ(formatted(2.2e-8, ".1e"), "2.2e-08");
  EXPECT_EQ(formatted(-0.00004, ".4f"), "0.0000");  // not "-0.0000"
  EXPECT_EQ(formatted(-0.2, ".0f"), "0");
  EXPECT_EQ(formatted(-0.6, ".0f"), "-1");
  EXPECT_EQ(formatted(0.906308, ""), "0.906308");
  EXPECT_EQ(formatted(std::nan(""), ".2f"), "undefined");
  EXPECT_EQ(formatted(INFINITY, ".2f"), "∞");
  EXPECT_EQ(formatted(-INFINITY, ".2f"), "−∞");
  EXPECT_EQ(formatted(Eigen::MatrixXd(Eigen::Vector3d(40, 90, -0.01)), ".0f"), "(40, 90, 0)");
  Eigen::MatrixXd m(2, 2);
  m << 1, 0, 0, -1;
  EXPECT_EQ(formatted(m, ".1f"), "[1.0 0.0; 0.0 -1.0]");
  EXPECT_EQ(formatted(std::string("α−γ"), ""), "α−γ");
  EXPECT_THROW(formatted(std::string("α−γ"), ".2f"), std::invalid_argument);
  for (const char* bad : {"2f", ".f", ".2", "+", ".2x", ".123f", "f2", " .2f"}) {
    EXPECT_FALSE(parseReadoutFormat(bad)) << bad;
  }
}

TEST(ReadoutHolds, AFiniteNonZeroNumberOrWords) {
  EXPECT_TRUE(readoutHolds(2.0));
  EXPECT_FALSE(readoutHolds(0.0));
  EXPECT_FALSE(readoutHolds(std::nan("")));
  EXPECT_FALSE(readoutHolds(INFINITY));
  EXPECT_TRUE(readoutHolds(std::string("α+γ")));
  EXPECT_FALSE(readoutHolds(std::string()));
}

TEST(LessonProse, CutsAtPlaceholdersAndKeepsDoubledBraces) {
  const Prose p = parseProse("e = {elevation:.1f}°, {{not}} {at.e80.ring_rate_factor:.2f}");
  ASSERT_EQ(p.placeholders.size(), 2u);
  EXPECT_EQ(p.literals[0], "e = ");
  EXPECT_EQ(p.placeholders[0].ref.readout, "elevation");
  EXPECT_EQ(p.placeholders[0].ref.state, "");
  EXPECT_EQ(p.placeholders[0].format.precision, 1);
  EXPECT_EQ(p.literals[1], "°, {not} ");
  EXPECT_EQ(p.placeholders[1].ref.state, "e80");
  EXPECT_EQ(p.placeholders[1].ref.readout, "ring_rate_factor");
  EXPECT_EQ(renderProse(p, [](const Placeholder& x) { return "<" + x.ref.readout + ">"; }),
            "e = <elevation>°, {not} <ring_rate_factor>");
  // No prose at all (a step without a live line) renders as nothing: fuzz_lessons' first find.
  EXPECT_EQ(renderProse(Prose{}, [](const Placeholder&) { return "?"; }), "");
}

TEST(LessonProse, NamesWhatIsWrongAndWhere) {
  const struct {
    const char* text;
    std::size_t offset;
    const char* says;
  } cases[] = {
      {"a } b", 2, "lone '}'"},
      {"ab {open", 3, "without its '}'"},
      {"{x {y}", 0, "without its '}'"},
      {"x {}", 2, "not a readout's name"},
      {"{Elevation}", 0, "not a readout's name"},
      {"{e:.2q}", 0, "not a format"},
      {"{e:}", 0, "not a format"},
      {"{at.e80}", 0, "at.STATE.READOUT"},
  };
  for (const auto& c : cases) {
    try {
      parseProse(c.text);
      ADD_FAILURE() << c.text << " parsed";
    } catch (const ProseError& e) {
      EXPECT_EQ(e.offset, c.offset) << c.text;
      EXPECT_NE(e.message.find(c.says), std::string::npos) << c.text << ": " << e.message;
    }
  }
}

TEST(LessonCondition, ANameItsNegationOrAComparison) {
  EXPECT_TRUE(conditionHolds(parseCondition("locked"), 1.0));
  EXPECT_TRUE(conditionHolds(parseCondition("not locked"), 0.0));
  EXPECT_TRUE(conditionHolds(parseCondition("effective_dof < 2"), 1.0));
  EXPECT_FALSE(conditionHolds(parseCondition("effective_dof < 2"), 2.0));
  EXPECT_TRUE(conditionHolds(parseCondition("x >= 0.5"), 0.5));
  EXPECT_TRUE(conditionHolds(parseCondition("x != 3"), 2.0));
  // Undefined is neither below nor above anything.
  EXPECT_FALSE(conditionHolds(parseCondition("x < 90"), std::nan("")));
  EXPECT_FALSE(conditionHolds(parseCondition("x >= 90"), std::nan("")));
  EXPECT_EQ(parseCondition("at.fast.inner_roll_max").ref.state, "fast");
  for (const char* bad : {"x = 2", "x < two", "not x < 2", "x <", "X"}) {
    EXPECT_THROW(parseCondition(bad), ProseError) << bad;
  }
}

// The errors of a lesson file's text, parsed and then checked against the labs.
std::vector<std::string> errorsOf(const std::string& text) {
  ParsedLessons parsed = parseLessonFile(text, "my.toml");
  if (!parsed.errors.empty()) return parsed.errors;
  Labs labs;
  return checkLessons(parsed.chapter, labs);
}

constexpr const char* kHead = "chapter = \"Mine\"\nlab = \"gunner\"\n\n[[step]]\ntitle = \"T\"\n";

TEST(LessonFile, EachMistakeIsOneErrorWithItsFileAndLine) {
  const struct {
    std::string body;  // after kHead, whose last line is 5
    std::string error;
  } cases[] = {
      {"question = \"Q\"\nanswer = \"A\"\ncolour = \"red\"\n",
       "my.toml:8: unknown key \"colour\" in a [[step]]"},
      {"question = \"Q\"\n", "my.toml:4: a step needs its answer"},
      {"question = \"Q\"\nanswer = \"A\"\nlab = \"gunnr\"\n", "my.toml:4: no lab \"gunnr\""},
      {"question = \"Q\"\nanswer = \"\"\"\nfirst line\nand {ring_rate_factr:.2f}\"\"\"\n",
       "my.toml:9: the answer: the gunner lab has no readout \"ring_rate_factr\""},
      {"question = \"Q {at.e80.elevation}\"\nanswer = \"A\"\n",
       "my.toml:6: the question: the step has no state \"e80\""},
      {"question = \"Q\"\nanswer = \"{elevation:.2}\"\n",
       "my.toml:7: answer: \".2\" is not a format"},
      {"question = \"Q\"\nanswer = \"A {\"\n", "my.toml:7: answer: a '{' without its '}'"},
      {"question = \"Q {effective_dof:.0f}\"\nanswer = \"A\"\nconceal = [\"effective_dof\"]\n",
       "my.toml:6: the question shows \"effective_dof\", which the step conceals"},
      {"question = \"Q\"\nanswer = \"A\"\nconceal = [\"elevation\"]\n",
       "my.toml:8: conceal: \"elevation\" is drawn nowhere a lesson can hide it"},
      {"question = \"Q\"\nanswer = \"A\"\nconceal = [\"dof\"]\n",
       "my.toml:8: conceal: the gunner lab has no readout \"dof\""},
      {"question = \"Q\"\nanswer = \"A\"\n[step.setup]\ngunner.elevation = 100\n",
       "my.toml:8: setup: elevation must be within [-90, 90] degrees"},
      {"question = \"Q\"\nanswer = \"A\"\n[step.setup]\ngunner.elevaton = 10\n",
       "my.toml:8: setup: unknown key"},
      {"question = \"Q\"\nanswer = \"A\"\n[step.setup]\npreset = \"gimbal-zyx\"\n",
       "my.toml:8: setup: preset \"gimbal-zyx\" is a scene of the gimbal lab, not the gunner lab"},
      {"question = \"Q\"\nanswer = \"A\"\n[step.setup]\npreset = \"nope\"\n",
       "my.toml:8: setup: unknown preset 'nope'; valid: control-shortest"},
      {"question = \"Q\"\nanswer = \"A\"\nactivity = \"dance\"\n",
       "my.toml:8: the gunner lab has no activity \"dance\" (its: slide, aim-pass)"},
      {"question = \"Q\"\nanswer = [{ text = \"A\", when = \"dof > 1\" }]\n",
       "my.toml:7: when: the gunner lab has no readout \"dof\""},
      {"question = \"Q\"\nanswer = [{ text = \"A\", when = \"x = 1\" }]\n",
       "my.toml:7: when: \"=\" is not a comparison"},
      {"question = \"Q\"\nanswer = [{ text = \"A\", style = \"loud\" }]\n",
       "my.toml:7: style is \"answer\" or \"warning\", not \"loud\""},
      {"question = \"Q\"\nanswer = \"A\"\n[step.at.e80]\ngunner.elevation = 91\n",
       "my.toml:8: at.e80: elevation must be within [-90, 90] degrees"},
      {"question = \"Q\"\nanswer = \"A\"\ntitle = \"again\"\n", "my.toml:8:"},  // TOML's own
  };
  for (const auto& c : cases) {
    const std::vector<std::string> errors = errorsOf(kHead + c.body);
    ASSERT_EQ(errors.size(), 1u) << c.body << (errors.empty() ? "" : "\n" + errors[0]);
    EXPECT_EQ(errors[0].rfind(c.error, 0) == 0 || errors[0].find(c.error) != std::string::npos,
              true)
        << c.body << "\ngot:      " << errors[0] << "\nexpected: " << c.error;
  }
}

TEST(LessonFile, AFileWithoutChapterOrStepsSaysSo) {
  const std::vector<std::string> errors = errorsOf("lab = \"gunner\"\n");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0], "my.toml:1: the file needs its chapter = \"...\"");
  EXPECT_EQ(errors[1], "my.toml:1: the file needs its steps, each a [[step]]");
  // Not TOML at all: toml++'s own message, at its line.
  const std::vector<std::string> syntax = errorsOf("chapter = \"x\"\n\n= 3\n");
  ASSERT_EQ(syntax.size(), 1u);
  EXPECT_EQ(syntax[0].rfind("my.toml:3: ", 0), 0u) << syntax[0];
  // Not UTF-8: refused, not shown as mojibake.
  EXPECT_EQ(errorsOf("chapter = \"\xff\"\n").size(), 1u);
}

TEST(LessonFile, AStepRendersFromTheLiveStateAndItsNamedStates) {
  ParsedLessons parsed = parseLessonFile(std::string(kHead) + R"(
question = "At {elevation:.0f}°?"
answer = [
  "×{ring_rate_factor:.2f} now, ×{at.e80.ring_rate_factor:.2f} at 80°.",
  { when = "effective_dof < 2", text = "Lost." },
]
[step.setup]
gunner.elevation = 25
[step.at.e80]
gunner.elevation = 80
)",
                                         "my.toml");
  ASSERT_TRUE(parsed.errors.empty()) << parsed.errors[0];
  Labs labs;
  ASSERT_TRUE(checkLessons(parsed.chapter, labs).empty());
  const LessonStepSource& step = parsed.chapter.steps[0];
  AppState s;
  setUpStep(step, labs, s);
  const Lab& gunner = labs.of("gunner");
  EXPECT_EQ(renderStepProse(step, step.question.prose, gunner, s, labs), "At 25°?");
  std::vector<AnswerText> answer = renderAnswer(step, gunner, s, labs);
  ASSERT_EQ(answer.size(), 1u);  // the DOF is not lost at 25°
  char expected[64];
  std::snprintf(expected, sizeof expected, "×%.2f now, ×%.2f at 80°.", 1 / std::cos(25 * kPi / 180),
                1 / std::cos(80 * kPi / 180));
  EXPECT_EQ(answer[0].text, expected);
  s = stateFromJson(R"({"gunner": {"elevation": 90}})", s, labs);
  answer = renderAnswer(step, gunner, s, labs);
  ASSERT_EQ(answer.size(), 2u);
  EXPECT_EQ(answer[0].text, "×∞ now, ×5.76 at 80°.");
  EXPECT_EQ(answer[1].text, "Lost.");
}

// Issue 21: det[a1 a2 a3] is one readout of the same name in both labs that show it, with
// its sign: −cos β for Z-Y-X (the gimbal panel's −0.9063 at 25°).
TEST(Readouts, TheGimbalAxesDeterminantReadsTheSameInTheGimbalAndTheRatesLab) {
  Labs labs;
  const AppState gimbal =
      stateFromJson(R"({"scene": "gimbal", "gimbal": {"sequence": "ZYX", "angles": [10, 25, 30]}})",
                    AppState{}, labs);
  const AppState rates = stateFromJson(
      R"({"scene": "rates", "rates": {"sequence": "ZYX", "start": [10, 25, 30], "time": 0}})",
      AppState{}, labs);
  const auto det = [&](const char* lab, const AppState& s) {
    const std::vector<Readout> readouts = labs.of(lab).readouts();
    return std::get<double>(findReadout(readouts, "axes_det")->value(s));
  };
  EXPECT_NEAR(det("gimbal", gimbal), -std::cos(25 * kPi / 180), 1e-12);
  EXPECT_NEAR(det("rates", rates), -std::cos(25 * kPi / 180), 1e-9);
  EXPECT_EQ(formatted(det("gimbal", gimbal), ".4f"), "-0.9063");
}

// The shipped chapters: clean, in order, twenty-eight steps, the same on disk (where CI's
// `lessons check` reads them) as compiled in.
TEST(ShippedLessons, EveryFileChecksCleanAndMatchesWhatIsCompiledIn) {
  Labs labs;
  int steps = 0;
  for (const LessonChapter& chapter : builtinLessons()) {
    EXPECT_EQ(checkLessons(chapter, labs), std::vector<std::string>()) << chapter.file;
    steps += static_cast<int>(chapter.steps.size());
  }
  EXPECT_EQ(steps, 28);
  std::size_t onDisk = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LESSONS_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++onDisk;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    bool found = false;
    for (const lessons_data::EmbeddedFile& f : lessons_data::kFiles) {
      if (entry.path().filename() == f.name) found = text.str() == f.text;
    }
    EXPECT_TRUE(found) << entry.path() << " differs from the one compiled in";
  }
  EXPECT_EQ(onDisk, lessons_data::kFileCount);
}

TEST(ShippedLessons, NoStepConcealsWhatItsQuestionOrLiveLineShows) {
  // checkLessons says so too; here the rule itself, read from the data.
  for (const LessonChapter& chapter : builtinLessons()) {
    for (const LessonStepSource& step : chapter.steps) {
      for (const ProseSource* p : {&step.question, &step.live}) {
        for (const Placeholder& placeholder : p->prose.placeholders) {
          EXPECT_EQ(std::count(step.conceal.begin(), step.conceal.end(), placeholder.ref.readout),
                    0)
              << step.title << ": " << placeholder.ref.readout;
        }
      }
    }
  }
}

}  // namespace
}  // namespace gimbal::labs
