// The state file format: round trips, partial files, and errors that say where.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "files/atomic_file.hpp"
#include "labs/gimbal/gimbal_state.hpp"
#include "labs/gunner/gunner_state.hpp"
#include "labs/state_file.hpp"
#include "rotation_input/rotation_input.hpp"
#include "text/printable.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;

AppState sample() {
  AppState s;
  s.lab = "gimbal";
  s.section<GunnerState>().azimuthDeg = -12.5;
  s.section<GunnerState>().elevationDeg = 80;
  s.section<GunnerState>().target.show = false;
  s.section<GunnerState>().target.azimuthDeg = 100;
  s.section<GunnerState>().target.elevationDeg = -5;
  s.section<GimbalState>().sequence = *EulerSequence::parse("zxz");
  s.section<GimbalState>().alphaDeg = 40;
  s.section<GimbalState>().betaDeg = 90;
  s.section<GimbalState>().gammaDeg = 15;
  s.section<GimbalState>().passive = true;
  scene::Camera camera;
  camera.eye = {1, 2, 3};
  camera.target = {0, 0, 0.5f};
  camera.fovYDegrees = 55;
  s.camera = camera;
  s.showPanels = false;
  return s;
}

void expectSame(const AppState& a, const AppState& b) {
  EXPECT_STREQ(labs::labName(a.lab), labs::labName(b.lab));  // "" stands for the first lab
  EXPECT_EQ(a.section<GunnerState>().azimuthDeg, b.section<GunnerState>().azimuthDeg);
  EXPECT_EQ(a.section<GunnerState>().elevationDeg, b.section<GunnerState>().elevationDeg);
  EXPECT_EQ(a.section<GunnerState>().target.show, b.section<GunnerState>().target.show);
  EXPECT_EQ(a.section<GunnerState>().target.azimuthDeg, b.section<GunnerState>().target.azimuthDeg);
  EXPECT_EQ(a.section<GunnerState>().target.elevationDeg,
            b.section<GunnerState>().target.elevationDeg);
  EXPECT_EQ(a.section<GimbalState>().sequence.name(), b.section<GimbalState>().sequence.name());
  EXPECT_EQ(a.section<GimbalState>().alphaDeg, b.section<GimbalState>().alphaDeg);
  EXPECT_EQ(a.section<GimbalState>().betaDeg, b.section<GimbalState>().betaDeg);
  EXPECT_EQ(a.section<GimbalState>().gammaDeg, b.section<GimbalState>().gammaDeg);
  EXPECT_EQ(a.section<GimbalState>().passive, b.section<GimbalState>().passive);
  EXPECT_EQ(a.camera.has_value(), b.camera.has_value());
  if (a.camera && b.camera) {  // an automatic camera is placed by the lab; it has no fields
    EXPECT_EQ(a.camera->eye, b.camera->eye);
    EXPECT_EQ(a.camera->target, b.camera->target);
    EXPECT_EQ(a.camera->up, b.camera->up);
    EXPECT_EQ(a.camera->fovYDegrees, b.camera->fovYDegrees);
  }
  EXPECT_EQ(a.showPanels, b.showPanels);
}

std::string errorOf(const std::string& text) {
  try {
    labs::stateFromJson(text, AppState{});
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

TEST(StateJson, RoundTripsEveryField) {
  const AppState s = sample();
  expectSame(labs::stateFromJson(labs::stateToJson(s), AppState{}), s);
  // A default state (auto camera) round-trips too.
  expectSame(labs::stateFromJson(labs::stateToJson(AppState{}), sample()), AppState{});
}

TEST(StateJson, MissingKeysKeepTheBase) {
  const AppState base = sample();
  const AppState s = labs::stateFromJson(R"({"gunner": {"elevation": 25}})", base);
  EXPECT_EQ(s.section<GunnerState>().elevationDeg, 25);
  EXPECT_EQ(s.section<GunnerState>().azimuthDeg, base.section<GunnerState>().azimuthDeg);
  EXPECT_EQ(s.section<GimbalState>().sequence.name(), base.section<GimbalState>().sequence.name());
}

TEST(StateJson, SyntaxErrorsGiveLineAndColumn) {
  const std::string e =
      errorOf("{\n  \"scene\": \"gunner\",\n  \"gunner\": {\"elevation\": 2x}\n}");
  EXPECT_NE(e.find("line 3, column"), std::string::npos) << e;
  EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
}

TEST(StateJson, BadValuesAreNamed) {
  EXPECT_NE(errorOf(R"({"scene": "cockpit"})").find("valid: gunner, gimbal"), std::string::npos);
  EXPECT_NE(errorOf(R"({"gunner": {"elevation": 91}})").find("[-90, 90]"), std::string::npos);
  EXPECT_NE(errorOf(R"({"gunner": {"elevaton": 10}})").find("unknown key 'elevaton'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"gimbal": {"sequence": "ZZX"}})").find("valid: XYZ"), std::string::npos);
  EXPECT_NE(errorOf(R"({"gimbal": {"angles": [1, 2]}})").find("array of 3"), std::string::npos);
  EXPECT_NE(errorOf(R"({"panels": "yes"})").find("true or false"), std::string::npos);
  EXPECT_NE(errorOf(R"([1, 2])").find("JSON object"), std::string::npos);
}

class StateFile : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("gimbal-state-test-" + std::to_string(getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(StateFile, SaveThenLoadGivesTheSameState) {
  const std::string path = (dir / "s.json").string();
  labs::saveStateFile(path, sample());
  expectSame(labs::loadStateFile(path, AppState{}), sample());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST_F(StateFile, CorruptFileNamesThePathAndKeepsNothingHalfApplied) {
  const std::string path = (dir / "bad.json").string();
  writeFileAtomically(path, "{\"gunner\": {\"elevation\": 10}, \"scene\": ");
  try {
    labs::loadStateFile(path, sample());
    FAIL() << "expected a StateError";
  } catch (const StateError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
  EXPECT_THROW(labs::loadStateFile((dir / "missing.json").string(), sample()), StateError);
}

TEST_F(StateFile, FailedWriteLeavesTheOldFileAndNoTemporary) {
  const std::string path = (dir / "keep.json").string();
  writeFileAtomically(path, "old");
  EXPECT_THROW(writeFileAtomically((dir / "no-such-dir" / "x.json").string(), "new"), FileError);
  EXPECT_EQ(readFile(path, 100), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// ---- hostile input (README, Limits and hostile input) ----------------------------------

// A message as every caller prints it: one line, no control characters, not the input whole.
void expectOneShortLine(const std::string& message, std::size_t maxBytes = 600) {
  EXPECT_FALSE(message.empty());
  EXPECT_EQ(printable(message), message) << "control characters in: " << printable(message);
  EXPECT_LE(message.size(), maxBytes) << message.substr(0, 200);
}

TEST(StateJson, NumbersOutOfRangeAreOneLineErrorsNotExceptionsOfTheParser) {
  for (const char* text : {R"({"gunner": {"azimuth": 1e999}})",
                           R"({"gunner": {"azimuth": -1e999}})", R"({"camera": {"fov": 1e400}})"}) {
    const std::string e = errorOf(text);
    EXPECT_NE(e.find("number overflow"), std::string::npos) << e;
    EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
    expectOneShortLine(e);
  }
  // Integers too large for any integer type are read as doubles, then range-checked.
  EXPECT_NE(errorOf(R"({"gunner": {"azimuth": 123456789012345678901234567890}})").find("±1e+06"),
            std::string::npos);
}

TEST(StateJson, NestingDeeperThanTheLimitIsRefusedWithoutRecursion) {
  // 100,000 levels once overflowed the stack in dump(); now the parser stops at level 9.
  const std::string deep =
      R"({"scene": )" + std::string(100000, '[') + std::string(100000, ']') + "}";
  const std::string e = errorOf(deep);
  EXPECT_NE(e.find("nested deeper than 8 levels"), std::string::npos) << e;
  expectOneShortLine(e);
  // Eight levels parse (and are then refused for what they are, not for their depth).
  const std::string eight = R"({"scene": )" + std::string(7, '[') + std::string(7, ']') + "}";
  EXPECT_NE(errorOf(eight).find("unknown scene an array"), std::string::npos) << errorOf(eight);
  const std::string nine = R"({"scene": )" + std::string(8, '[') + std::string(8, ']') + "}";
  EXPECT_NE(errorOf(nine).find("nested deeper"), std::string::npos) << errorOf(nine);
}

TEST(StateJson, MessagesQuoteAtMostAShortPrefixOfAValue) {
  const std::string huge(1 << 20, 'x');
  for (const std::string& text :
       {R"({"scene": ")" + huge + R"("})", R"({"gimbal": {"sequence": ")" + huge + R"("}})",
        R"({")" + huge + R"(": 1})", R"({"scene": )" + huge + "}", "[\"" + huge}) {
    expectOneShortLine(errorOf(text));
  }
  EXPECT_NE(errorOf(R"({"scene": {"a": [1, 2, 3]}})").find("unknown scene an object"),
            std::string::npos);
}

TEST(StateJson, ControlCharactersInKeysAndValuesAreEscaped) {
  const std::string key = errorOf("{\"gunner\": {\"elev\\nation\\u001b[2J\": 1}}");
  EXPECT_NE(key.find("unknown key 'elev\\nation\\x1b[2J'"), std::string::npos) << key;
  const std::string value = errorOf(R"({"scene": "gun\r\nner\u2028"})");
  EXPECT_NE(value.find("unknown scene 'gun\\r\\nner\\u2028'"), std::string::npos) << value;
  // A raw newline inside a string is a syntax error; its message is one line too.
  expectOneShortLine(errorOf("{\"scene\": \"gun\nner\"}"));
}

TEST(StateJson, CamerasOutsideTheLimitsAreRefusedByName) {
  const auto camera = [](const std::string& fields) {
    return errorOf(R"({"camera": {"eye": [9, -7, 8], "target": [0, 0, 4], )" + fields + "}}");
  };
  EXPECT_NE(camera(R"("fov": 0)").find("camera.fov must be within [5, 120] degrees, got 0"),
            std::string::npos);
  EXPECT_NE(camera(R"("fov": -40)").find("camera.fov"), std::string::npos);
  EXPECT_NE(camera(R"("fov": 1e300)").find("got 1e+300"), std::string::npos);
  EXPECT_NE(camera(R"("eye": [1e39, 0, 0])").find("camera.eye must be [0.1, 200] m from"),
            std::string::npos)
      << camera(R"("eye": [1e39, 0, 0])");
  EXPECT_NE(camera(R"("eye": [0, 0, 4])").find("camera.eye must be"), std::string::npos);
  EXPECT_NE(camera(R"("target": [600, 0, 0], "eye": [650, 0, 0])").find("camera.target must be"),
            std::string::npos);
  EXPECT_NE(camera(R"("eye": [0, 0, 10], "up": [0, 0, 1])").find("off the view direction"),
            std::string::npos);
  EXPECT_NE(camera(R"("up": [0, 0, 0])").find("camera.up must have a length"), std::string::npos);
  EXPECT_NE(camera(R"("up": [0, 0, 1e300])").find("camera.up must have a length"),
            std::string::npos);
  EXPECT_EQ(camera(R"("fov": 120, "up": [0, 0, 2])"), "");
}

TEST(StateJson, AnglesOutsideTheLimitsAreRefusedByName) {
  EXPECT_NE(errorOf(R"({"gunner": {"azimuth": 1e7}})").find("gunner.azimuth must be finite"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"gunner": {"target": {"azimuth": -1e300}}})").find("gunner.target.azimuth"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"gimbal": {"angles": [0, 1e6, 1.0000001e6]}})").find("gimbal.angles"),
            std::string::npos);
  EXPECT_EQ(errorOf(R"({"gimbal": {"angles": [-1e6, 0, 1e6]}})"), "");
}

// The property the window relies on (app/window/window_app.cpp, keepValid): every state that
// passes labs::validateState writes a file that reads back as the same state, bit for bit.
TEST(StateJson, EveryValidStateSavesAndLoadsBackTheSame) {
  std::mt19937_64 random(13);
  const auto uniform = [&random](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  // Values from the whole range, its ends, and the awkward ones in between.
  const auto angle = [&](double limit) {
    switch (random() % 4) {
      case 0:
        return uniform(-limit, limit);
      case 1:
        return (random() % 2 ? 1 : -1) * limit;
      case 2:
        return std::ldexp(uniform(-1, 1), -static_cast<int>(random() % 1070));  // tiny, subnormal
      default:
        return std::nextafter(limit * uniform(-1, 1), 0.0);
    }
  };
  const std::vector<std::string>& sequences = EulerSequence::allNames();
  int valid = 0;
  for (int i = 0; i < 20000; ++i) {
    AppState s;
    s.lab = random() % 2 ? "gunner" : "gimbal";
    s.section<GunnerState>().azimuthDeg = angle(rotation_input::kMaxAngleDegrees);
    s.section<GunnerState>().elevationDeg = angle(90);
    s.section<GunnerState>().target.show = random() % 2;
    s.section<GunnerState>().target.azimuthDeg = angle(rotation_input::kMaxAngleDegrees);
    s.section<GunnerState>().target.elevationDeg = angle(90);
    s.section<GimbalState>().sequence =
        *EulerSequence::parse(sequences[random() % sequences.size()]);
    s.section<GimbalState>().alphaDeg = angle(rotation_input::kMaxAngleDegrees);
    s.section<GimbalState>().betaDeg = angle(rotation_input::kMaxAngleDegrees);
    s.section<GimbalState>().gammaDeg = angle(rotation_input::kMaxAngleDegrees);
    s.section<GimbalState>().passive = random() % 2;
    if (random() % 3) {
      scene::Camera c;
      for (int k = 0; k < 3; ++k) {
        c.target[k] = static_cast<float>(angle(camera_limits::kMaxTargetCoordinate));
        c.eye[k] = c.target[k] + static_cast<float>(uniform(-120, 120));
        c.up[k] = static_cast<float>(uniform(-2, 2));
      }
      c.fovYDegrees =
          static_cast<float>(uniform(camera_limits::kMinFovDegrees, camera_limits::kMaxFovDegrees));
      s.camera = c;
    }
    s.showPanels = random() % 2;
    try {
      labs::validateState(s);
    } catch (const StateError&) {
      continue;  // the window never holds such a state
    }
    ++valid;
    const std::string text = labs::stateToJson(s);
    const AppState loaded = labs::stateFromJson(text, AppState{});
    expectSame(loaded, s);
    ASSERT_EQ(labs::stateToJson(loaded), text);
    if (HasFailure()) break;
  }
  EXPECT_GT(valid, 10000);
}

TEST_F(StateFile, FilesOverTheLimitAndFilesThatAreNotRegularAreRefused) {
  const auto errorOfFile = [](const std::string& path) {
    try {
      labs::loadStateFile(path, AppState{});
    } catch (const StateError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // /dev/zero once read until memory ran out.
  EXPECT_NE(errorOfFile("/dev/zero").find("/dev/zero: not a regular file"), std::string::npos)
      << errorOfFile("/dev/zero");
  EXPECT_NE(errorOfFile(dir.string()).find("not a regular file"), std::string::npos);
  // A FIFO with no writer is refused at once, not waited on.
  const std::string fifo = (dir / "fifo").string();
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(errorOfFile(fifo).find("not a regular file"), std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  // One byte over 1 MiB: refused, and the message states the limit.
  const std::string big = (dir / "big.json").string();
  std::ofstream(big) << std::string(json_fields::kMaxFileBytes + 1, ' ');
  EXPECT_NE(errorOfFile(big).find("1048577 bytes, over the limit of 1048576 bytes"),
            std::string::npos)
      << errorOfFile(big);
  // At the limit it is read (and is then only whitespace, a syntax error).
  std::ofstream(big, std::ios::trunc) << std::string(json_fields::kMaxFileBytes - 2, ' ') << "{}";
  EXPECT_EQ(errorOfFile(big), "");
}

TEST(Printable, EscapesControlCharactersAndCutsAtACharacterBoundary) {
  EXPECT_EQ(printable("plain °α text"), "plain °α text");
  EXPECT_EQ(printable("a\nb\rc\td\x1b[0m\x7f"), "a\\nb\\rc\\td\\x1b[0m\\x7f");
  EXPECT_EQ(printable("nel\xc2\x85 ls\xe2\x80\xa8"), "nel\\u0085 ls\\u2028");
  EXPECT_EQ(printable(std::string("nul\0end", 7)), "nul\\x00end");
  // A lead byte without its continuation is shown by its value and does not swallow the
  // newline after it; so is any byte that is not UTF-8.
  EXPECT_EQ(printable("\xc2\n"), "\\xc2\\n");
  EXPECT_EQ(printable("gun\xff"), "gun\\xff");
  EXPECT_EQ(printable("abcdefghij", 8), "abcde...");
  EXPECT_EQ(printable("abcdefgh", 8), "abcdefgh");
  EXPECT_EQ(printable("αβγδε", 8), "αβ...");           // never half a character
  EXPECT_EQ(printable("\n\n\n\n\n", 8), "\\n\\n...");  // never half an escape
  const std::string once = printable("x\ny\u2028z" + std::string(5000, 'w'));
  EXPECT_EQ(printable(once), once);
  EXPECT_LE(once.size(), kMessageBytes);
  EXPECT_EQ(quoteValue(std::string(200, 'k')),
            "'" + std::string(kQuotedValueBytes - 3, 'k') + "...' (cut from 200 bytes)");
  EXPECT_EQ(quoteValue(std::string(kQuotedValueBytes, 'k')),
            "'" + std::string(kQuotedValueBytes, 'k') + "'");
}

// Issue 20, item 5: an axis of any nonzero length is an axis (its norm, 1e-200, underflows
// when squared; the state file compares it with zero instead).
TEST(StateJson, AnAxisOfAnyNonzeroLengthIsAccepted) {
  EXPECT_EQ(errorOf(R"({"control": {"start": {"axis": [1e-200, 0, 0], "angle": 10}}})"), "");
  EXPECT_EQ(errorOf(R"({"control": {"desired": {"axis": [0, 0, 1e300], "angle": 10}}})"), "");
  EXPECT_NE(errorOf(R"({"control": {"start": {"axis": [0, 0, 0], "angle": 10}}})")
                .find("control.start.axis must be nonzero"),
            std::string::npos);
}

}  // namespace
}  // namespace gimbal
