// Issue 13, "Hostile input never crashes it": every kind of bad input, to every command, as
// a real process. Each refusal must be exit status 2, exactly one line on stderr naming
// what was wrong, nothing on stdout, and no file created or changed. None of these cases
// gets as far as rendering, so no GL is needed (the window's cases fail before it would
// look for a display; DISPLAY is unset anyway).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run_command.hpp"

namespace gimbal {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;

class HostileInput : public ::testing::Test {
 protected:
  void SetUp() override {
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("gimbal-hostile-" + std::string(info->name()) + "-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // The window's layout and default state file would go here; nothing may appear.
    setenv("XDG_CONFIG_HOME", path("config").c_str(), 1);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
    return path(name);
  }

  // Every file below the test's directory, the working directory's names, with contents.
  std::map<std::string, std::string> files() const {
    std::map<std::string, std::string> all;
    for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
      std::string contents = "(not a regular file)";
      if (entry.is_regular_file()) {
        std::ifstream in(entry.path(), std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        contents = s.str();
      }
      all[entry.path().string()] = contents;
    }
    for (const auto& entry : fs::directory_iterator(fs::current_path())) {
      all["cwd:" + entry.path().filename().string()] = "";
    }
    return all;
  }

  // Runs gimbal-lab and checks the refusal: status 2, one line naming `part`, nothing on
  // stdout, no file created or changed.
  void expectRefused(const std::vector<std::string>& args, const std::string& part) {
    const auto before = files();
    const CommandResult r = test::runCommand(GIMBAL_LAB_EXE, args);
    std::string shown;
    for (const auto& a : args) shown += " " + a.substr(0, 60);
    EXPECT_EQ(r.exitCode, 2) << shown << "\nstderr: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << shown << "\nstderr: " << r.err;
    EXPECT_EQ(r.err.back(), '\n') << shown;
    EXPECT_NE(r.err.find(part), std::string::npos) << shown << "\nstderr: " << r.err;
    EXPECT_EQ(r.out, "") << shown;
    EXPECT_LE(r.err.size(), 2100u) << shown;
    EXPECT_TRUE(files() == before) << shown << ": a file was created or changed";
  }

  // The same input through `snapshot --state` and `window --state`.
  void expectStateRefused(const std::string& stateFile, const std::string& part) {
    expectRefused({"snapshot", "--state", stateFile, "-o", path("x.png")}, part);
    expectRefused({"window", "--state", stateFile}, part);
    expectRefused({"window", "--state", stateFile, "--frames", "3", "--screenshot", path("x.png")},
                  part);
  }

  fs::path dir_;
};

// 1. nlohmann's out_of_range (406) escaped and aborted the program (exit 134).
TEST_F(HostileInput, NumbersTooLargeForADoubleInTheStateFile) {
  expectStateRefused(write("s.json", R"({"gunner":{"azimuth":1e999}})"),
                     "number overflow parsing '1e999'");
  expectStateRefused(write("t.json", R"({"camera":{"fov":-1e999}})"), "number overflow");
  expectStateRefused(write("u.json", R"({"gimbal":{"angles":[1,2,3e400]}})"), "number overflow");
}

// 2. A scene of 100,000 nested [ overflowed the stack (SIGSEGV) through dump().
TEST_F(HostileInput, DeepNestingInTheStateFile) {
  expectStateRefused(write("deep.json", R"({"scene": )" + std::string(100000, '[')),
                     "nested deeper than 8 levels");
  std::string objects;
  for (int i = 0; i < 100000; ++i) objects += R"({"a": )";
  expectStateRefused(write("deep2.json", R"({"gunner": {"target": )" + objects),
                     "nested deeper than 8 levels");
  // A long value is quoted by a short prefix only.
  expectStateRefused(write("long.json", R"({"scene": ")" + std::string(500000, 'x') + R"("})"),
                     "unknown scene 'xxxxxxxx");
}

// 3. --state /dev/zero read until memory ran out.
TEST_F(HostileInput, StateFilesThatAreNotRegularOrTooLarge) {
  expectStateRefused("/dev/zero", "cannot read /dev/zero: not a regular file");
  expectStateRefused(dir_.string(), "not a regular file");
  const std::string fifo = path("fifo");
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  expectStateRefused(fifo, "not a regular file");  // refused at once, not waited on
  expectStateRefused(write("big.json", std::string((1 << 20) + 1, ' ')),
                     "1048577 bytes, over the limit of 1048576 bytes");
}

// 6. Cameras that rendered one flat colour, and "fov": null that could not be read back.
TEST_F(HostileInput, CamerasOutsideTheLimits) {
  const auto camera = [this](const std::string& name, const std::string& fields) {
    return write(name, R"({"camera": {"eye": [9, -7, 8], "target": [0, 0, 4], "up": [0, 0, 1], )" +
                           fields + "}}");
  };
  expectStateRefused(camera("fov0.json", R"("fov": 0)"),
                     "camera.fov must be within [5, 120] degrees, got 0");
  expectStateRefused(camera("fovneg.json", R"("fov": -40)"), "got -40");
  expectStateRefused(camera("fovhuge.json", R"("fov": 1e300)"), "got 1e+300");
  expectStateRefused(camera("eyefar.json", R"("fov": 40, "eye": [1e39, 0, 0])"),
                     "camera.eye must be [0.1, 200] m from camera.target");
  expectStateRefused(camera("eyeat.json", R"("fov": 40, "eye": [0, 0, 4])"), "camera.eye must be");
  expectStateRefused(camera("upview.json", R"("fov": 40, "eye": [0, 0, 30])"),
                     "camera.up must be at least 0.5 degrees off the view direction");
  expectStateRefused(camera("upzero.json", R"("fov": 40, "up": [0, 0, 0])"), "camera.up");
  expectStateRefused(
      write("far.json", R"({"camera": {"eye": [1e6, 0, 10], "target": [1e6, 0, 0]}})"),
      "camera.target must be within ±500 m");
  expectStateRefused(write("angle.json", R"({"gimbal": {"angles": [1e300, 0, 0]}})"),
                     "gimbal.angles must be finite and within ±1e+06 degrees");
}

// 8. A key or argument with a newline was echoed verbatim: a message of two lines.
TEST_F(HostileInput, ControlCharactersAreEscapedInEveryEchoedValue) {
  expectStateRefused(write("key.json", "{\"gunner\": {\"elev\\nation\": 1}}"),
                     "unknown key 'elev\\nation'");
  expectStateRefused(write("scene.json", "{\"scene\": \"a\\u001b[31mred\\r\"}"),
                     "unknown scene 'a\\x1b[31mred\\r'");
  // fuzz_state's 10-minute run (issue 20): the labs' own names were echoed with dump().
  expectStateRefused(write("law.json", "{\"control\": {\"law\": \"sig\x7fn-eta\"}}"),
                     "unknown control.law 'sig\\x7fn-eta'");
  expectStateRefused(write("path.json", R"({"platform": {"path": [["pitch-over"], 1, 2]}})"),
                     "unknown platform.path an array");
  expectRefused({"snapshot", "--preset", "gunner\n25", "-o", path("x.png")},
                "unknown preset 'gunner\\n25'");
  expectRefused({"window", "--preset", "gunner\n25"}, "unknown preset 'gunner\\n25'");
  expectRefused({"snapshot", "--state", "/no/such\ndir/s.json", "-o", path("x.png")},
                "cannot read /no/such\\ndir/s.json");
  expectRefused({"snapshot", "--euler", "Z\nYX", "1", "2", "3", "-o", path("x.png")},
                "unknown Euler sequence 'Z\\nYX'");
  expectRefused({"snapshot", "--backend", "egl\r\n", "-o", path("x.png")},
                "unknown backend 'egl\\r\\n'");
  expectRefused({"snapshot", "--sweep", "roll\n:0:1:1", "-o", path("f")}, "'roll\\n:0:1:1'");
  expectRefused({"snapshot", "--bogus\nflag"}, "--bogus\\nflag");
  expectRefused({"convert", "--from", "euler:Z\nYX", "--to", "matrix", "1", "2", "3"}, "\\n");
  expectRefused({"convert", "--from", "matrix", "--to", "quaternion", "1\n", "0", "0", "0", "1",
                 "0", "0", "0", "1"},
                "1\\n");
  expectRefused({"simulate", "control", "--inertia",  "1", "2", "3", "--k", "1",     "--kd",
                 "2",        "--start", "axis-angle", "0", "0", "1", "10",  "--law", "plain\u2028",
                 "--step",   "0.1",     "--duration", "1"},
                "unknown --law 'plain\\u2028'");
}

// 9. The smaller ones.
TEST_F(HostileInput, EmptyNamesAndCountsOutsideTheirRange) {
  expectRefused({"snapshot", "--preset", "", "-o", path("x.png")}, "unknown preset ''; valid: ");
  expectRefused({"window", "--preset", ""}, "unknown preset ''");
  expectRefused({"snapshot", "--state", "", "-o", path("x.png")}, "--state needs a file name");
  expectRefused({"window", "--state", ""}, "--state needs a file name");
  expectRefused({"window", "--frames", "1", "--screenshot", path("x.png")},
                "--frames must be within 3..10000, got 1");
  expectRefused({"window", "--frames", "0", "--screenshot", path("x.png")}, "got 0");
  expectRefused({"window", "--frames", "2000000000", "--screenshot", path("x.png")},
                "--frames must be within 3..10000");
  expectRefused({"window", "--bench-frames", "0"}, "--bench-frames must be within 1..10000");
  expectRefused({"window", "--frames", "5", "--screenshot", ""}, "--screenshot needs a file name");
  expectRefused({"window", "--frames", "5", "--screenshot", path("missing/x.png")},
                "--screenshot: cannot write into " + path("missing"));
  expectRefused({"window", "--frames", "5", "--screenshot", dir_.string()}, "is a directory");
  expectRefused({"window", "--screenshot-dir", path("missing")},
                "--screenshot-dir: cannot write into");
  expectRefused({"window", "--screenshot-dir", ""}, "--screenshot-dir needs a directory");
  expectRefused({"window", "--scale", "nan"}, "--scale");
  expectRefused({"window", "--scale", "1e39"}, "--scale");
  expectRefused({"window", "--width", "-100"}, "--width and --height must be within 16..8192");
  expectRefused({"snapshot", "--width", "99999999999", "-o", path("x.png")}, "--width");
}

// 7. A sweep that ends exactly at 90 must not be refused for a last frame of 90 + 1e-14.
// (Rendering it is snapshot_tests' SweepEndsExactlyAtTo; here only the refusals.)
TEST_F(HostileInput, SweepsThatCannotBeWritten) {
  expectRefused({"snapshot", "--sweep", "elevation:0:90:-1", "-o", path("f")},
                "--sweep step '-1' does not lead from '0' to '90'");
  expectRefused({"snapshot", "--sweep", "elevation:0:1e-200:-1e-200", "-o", path("f")},
                "does not lead");
  expectRefused({"snapshot", "--sweep", "azimuth:-1e308:1e308:1", "-o", path("f")},
                "the limit is 10000");
  expectRefused({"snapshot", "--sweep", "elevation:80:100:5", "-o", path("f")},
                "--sweep elevation = 95: elevation must be within [-90, 90]");
}

// ---- issue 20: never a wrong number ---------------------------------------------------

const std::string kControlRun =
    "simulate control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle 0 0 1 350 --law plain ";

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string word; in >> word;) out.push_back(word);
  return out;
}

// 3. Explicit RK4 went unstable and printed nan and 5.4e277 with exit 0. Now a step beyond
// h·λ_max = 2.5 is refused, naming the longest that works (docs/math.md §5: λ_max = 100/s
// for K_d = 100 on I1 = 1, so 0.025 s).
TEST_F(HostileInput, StepsTooLongForTheIntegratorAreRefusedWithTheLongestThatWorks) {
  const std::string plant = "simulate control --inertia 1 2 3 --start axis-angle 0 0 1 350 ";
  expectRefused(words(plant + "--k 1 --kd 100 --law plain --step 0.1 --duration 30"),
                "--step '0.1' is too long for this body and these gains");
  expectRefused(words(plant + "--k 1 --kd 100 --law plain --step 0.1 --duration 30"),
                "the longest step that works is 0.0249988");
  expectRefused(words(plant + "--k 1e10 --kd 2 --law plain --step 0.01 --duration 1"), "too long");
  expectRefused(words(plant + "--k 1 --kd 1e10 --law plain --step 0.01 --duration 1"), "too long");
  expectRefused(words(plant + "--k 1 --kd 2 --start-rates 1000 0 0 --law plain --step 0.01 "
                              "--duration 1"),
                "too long");
  expectRefused(words(kControlRun + "--step 1e308 --duration 1e308"), "--step");
  expectRefused(
      words("simulate rates --omega 1e80 0 0 --start ZYX 0 0 0 --step 0.1 --duration 1"),
      "--step '0.1' is too long for |ω| = 1.00e+80 °/s: RK4 on eq. 9 needs h·|ω|/2 <= 2.5");
  expectStateRefused(
      write("stiff.json", R"({"scene": "control", "control": {"kd": [100], "h": 0.1}})"),
      "control.h = 0.1 s is too long for this body and these gains: RK4 is stable up to 0.02499");
}

// ... and a step just inside the bound runs, every number finite.
TEST_F(HostileInput, AStepJustInsideTheBoundGivesOnlyFiniteNumbers) {
  const CommandResult r = test::runCommand(
      GIMBAL_LAB_EXE, words("simulate control --inertia 1 2 3 --k 1 --kd 100 --start axis-angle "
                            "0 0 1 350 --law plain --step 0.0249 --duration 30 --every 10"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);  // the header
  int rows = 0;
  for (; std::getline(lines, line); ++rows) {
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      ASSERT_TRUE(std::isfinite(std::strtod(cell.c_str(), nullptr))) << line;
      ASSERT_EQ(cell.find("nan"), std::string::npos) << line;
    }
  }
  EXPECT_GT(rows, 100);
}

// ... and nlerp through the zero quaternion (q_B = −q_A, the long way from 0° to 360°) is
// undefined at s = ½, not 3.7e18 °/s and 2.4e15° long.
TEST_F(HostileInput, NlerpThroughTheZeroQuaternionIsUndefinedNotHuge) {
  const CommandResult r = test::runCommand(
      GIMBAL_LAB_EXE, words("simulate interpolate --from euler:ZYX 0 0 0 --to euler:ZYX 360 0 0 "
                            "--long-way --samples 3 --json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string middle = r.out.substr(r.out.find("\"s\":0.5"));
  EXPECT_NE(middle.find("\"omega_nlerp_deg\":null"), std::string::npos) << middle;
  EXPECT_NE(middle.find("\"length_nlerp_deg\":null"), std::string::npos) << middle;
  EXPECT_NE(r.out.find("\"slerp\":360"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"nlerp\":null"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("e+1"), std::string::npos) << "a huge number: " << r.out;
}

// 4. One angle limit (±1e6°, rotation_input::kMaxAngleDegrees) for every lab and option.
TEST_F(HostileInput, AnglesBeyondTheLimitAreRefusedByEveryLabAndOption) {
  const std::string limit = "every angle must be finite and within ±1e+06 degrees, got ";
  expectRefused(words("simulate rates --omega 0 0 1 --start ZYX 1e7 0 0 --step 0.1 --duration 1"),
                "--start: " + limit + "1e+07");
  expectRefused(words("simulate rates --omega 0 0 1 --radians --start ZYX 0 0 1e5 --step 0.1 "
                      "--duration 1"),
                "--start: " + limit);
  expectRefused(words("simulate control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle 0 0 1 "
                      "1e308 --law plain --step 0.01 --duration 1"),
                "--start: " + limit + "1e+308");
  expectRefused(words(kControlRun + "--desired euler:ZYX 0 -2e6 0 --step 0.01 --duration 1"),
                "--desired: " + limit + "-2e+06");
  expectRefused(words("simulate interpolate --from euler:ZYX 1e308 0 0 --to euler:ZYX 0 0 0 "
                      "--samples 3"),
                "--from: " + limit + "1e+308");
  const std::string state = "must be finite and within ±1e+06 degrees, got 1e+07";
  expectStateRefused(write("r.json", R"({"scene": "rates", "rates": {"start": [1e7, 0, 0]}})"),
                     "rates.start " + state);
  expectStateRefused(
      write("c.json", R"({"scene": "control", "control": {"start": {"angle": 1e7}}})"),
      "control.start.angle " + state);
  expectStateRefused(
      write("d.json", R"({"scene": "control", "control": {"desired": {"angle": 1e308}}})"),
      "control.desired.angle must be finite and within ±1e+06 degrees, got 1e+308");
}

// 5. An axis of any nonzero length is an axis, on the command line as in convert.
TEST_F(HostileInput, ATinyAxisIsAnAxis) {
  const CommandResult r = test::runCommand(
      GIMBAL_LAB_EXE, words("simulate control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle "
                            "1e-200 0 0 10 --law plain --step 0.01 --duration 0.01 --json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string q = r.out.substr(r.out.find("\"q\":["), 60);
  // A 10° turn about x: ε1 = sin 5° = 0.0871557...
  EXPECT_NE(q.find("[0.0871557"), std::string::npos) << q;
  expectRefused(words("simulate control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle 0 0 0 10 "
                      "--law plain --step 0.01 --duration 1"),
                "the axis of an axis-angle must be nonzero");
}

// 6. Numbers are decimal, whole numbers fit their type: nothing is saturated or guessed.
TEST_F(HostileInput, NumbersThatAreNotPlainDecimalOrDoNotFitAreRefused) {
  const std::string rates = "simulate rates --omega 0 0 1 --start ZYX 0 0 0 --step 0.1 ";
  expectRefused(words(rates + "--duration 1 --every 99999999999999999999"),
                "--every: '99999999999999999999' is out of range");
  expectRefused(words(rates + "--duration 1 --every 9223372036854775808"), "is out of range");
  expectRefused(words(rates + "--duration 1 --every 0x10"), "'0x10' is not a whole number");
  expectRefused({"snapshot", "--width", "2147483648", "-o", path("x.png")},
                "--width: '2147483648' is out of range");
  expectRefused({"window", "--frames", "2147483648", "--screenshot", path("x.png")},
                "is out of range");
  expectRefused({"simulate", "interpolate", "--from", "euler:ZYX", "0", "0", "0", "--to",
                 "euler:ZYX", "1", "0", "0", "--samples", "+3 "},
                "is not a whole number");
  std::vector<std::string> hex = words(rates + "--duration 1");
  hex[hex.size() - 3] = "0x10";  // --step 0x10
  expectRefused(hex, "'0x10' is not a number");
  hex[hex.size() - 3] = " 0.1";
  expectRefused(hex, "' 0.1' is not a number");
  hex[hex.size() - 3] = "0.1 ";
  expectRefused(hex, "'0.1 ' is not a number");
  expectRefused(
      {"snapshot", "--preset", "control-unwinding", "--sweep", "time:0x1:30:1", "-o", path("f")},
      "'0x1' is not a number");
}

// 7. Messages quote a short prefix and say it was cut, escape bytes that are not UTF-8, and
// print a refused number with every digit it needs.
TEST_F(HostileInput, MessagesQuoteShortEscapeAndShowEnoughDigits) {
  std::vector<std::string> longStep = words(kControlRun + "--step 1 --duration 1");
  longStep[longStep.size() - 3] = "1" + std::string(100000, '0') + "x";
  expectRefused(longStep, "(cut from 100002 bytes)");
  const CommandResult r = test::runCommand(GIMBAL_LAB_EXE, longStep);
  EXPECT_LE(r.err.size(), 200u) << r.err;

  const std::string bad = write("ff.json", "{\"scene\": \"gun\xff\"}");
  // nlohmann refuses the byte and quotes what it read: escaped, never the raw byte.
  expectStateRefused(bad, "ill-formed UTF-8 byte; last read: '\"gun\\xff'");
  const CommandResult s =
      test::runCommand(GIMBAL_LAB_EXE, {"snapshot", "--state", bad, "-o", path("x.png")});
  EXPECT_EQ(s.err.find('\xff'), std::string::npos) << "a raw 0xFF byte in the message";

  expectRefused({"snapshot", "--preset", "control-unwinding", "--sweep", "time:0:30.0000000001:1",
                 "-o", path("f")},
                "got 30.0000000001");
}

}  // namespace
}  // namespace gimbal
