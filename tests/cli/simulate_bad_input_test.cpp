// `gimbal-lab simulate`: every mistake in an otherwise good command line is one line on
// stderr, exit status 2 and nothing on stdout; and the help.
#include <gtest/gtest.h>

#include "simulate_support.hpp"

namespace gimbal {
namespace {

using namespace test;

// --- bad input --------------------------------------------------------------------------------

struct BadInput {
  const char* name;
  std::vector<std::string> args;
  const char* messagePart;
  friend void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }
};

class SimulateBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SimulateBadInput, OneLineOnStderrExit2NothingOnStdout) {
  const CommandResult r = simulate(GetParam().args);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(GetParam().messagePart), std::string::npos) << r.err;
}

// Every case is one mistake in an otherwise good command line.
const std::string kRates = "rates --omega 1 2 3 --start ZYX 0 0 0 ";
const std::string kControl = "control --start axis-angle 0 0 1 350 --law plain ";
const std::string kGains = "--inertia 1 2 3 --k 1 --kd 2 ";
const std::string kRun = "--step 0.01 --duration 1 ";

INSTANTIATE_TEST_SUITE_P(
    Rates, SimulateBadInput,
    ::testing::Values(
        BadInput{"MissingOmegaValue",
                 words("rates --omega 1 2 --start ZYX 0 0 0 --step 0.1 --duration 1"), "--omega"},
        BadInput{"MissingStartAngle",
                 words("rates --omega 1 2 3 --start ZYX 0 0 --step 0.1 --duration 1"), "--start"},
        BadInput{"MissingDuration", words(kRates + "--step 0.1"), "--duration is required"},
        BadInput{"MissingStepValue", words(kRates + "--duration 1 --step"), "--step"},
        BadInput{"ZeroStep", words(kRates + "--step 0 --duration 1"), "--step must be > 0"},
        BadInput{"NegativeStep", words(kRates + "--step -0.1 --duration 1"), "--step must be > 0"},
        BadInput{"ZeroDuration", words(kRates + "--step 0.1 --duration 0"),
                 "--duration must be > 0"},
        BadInput{"NegativeDuration", words(kRates + "--step 0.1 --duration -2"),
                 "--duration must be > 0"},
        BadInput{"TooManySteps", words(kRates + "--step 1e-6 --duration 10.5"), "at most 1000000 are allowed"},
        BadInput{"NaN", words("rates --omega 1 nan 3 --start ZYX 0 0 0 --step 0.1 --duration 1"),
                 "'nan' is not a finite number"},
        BadInput{"Inf", words(kRates + "--step 0.1 --duration inf"),
                 "'inf' is not a finite number"},
        // CLI11 reads "-inf" as an option, so the message is about --omega's count.
        BadInput{"MinusInf",
                 words("rates --omega 1 -inf 3 --start ZYX 0 0 0 --step 0.1 --duration 1"),
                 "--omega"},
        BadInput{"NotANumber", words(kRates + "--step x --duration 1"), "'x' is not a number"},
        BadInput{"UnknownSequence",
                 words("rates --omega 1 2 3 --start ZZY 0 0 0 --step 0.1 --duration 1"),
                 "unknown Euler sequence 'ZZY'; valid: XYZ"},
        BadInput{"EveryZero", words(kRates + "--step 0.1 --duration 1 --every 0"),
                 "--every must be >= 1"},
        BadInput{"CsvAndJson", words(kRates + "--step 0.1 --duration 1 --csv --json"), "excludes"},
        BadInput{"NoSubcommand", {}, "subcommand"}),
    [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(
    Control, SimulateBadInput,
    ::testing::Values(
        BadInput{"ZeroInertia", words(kControl + "--inertia 1 0 3 --k 1 --kd 2 " + kRun),
                 "--inertia: every value must be > 0"},
        BadInput{"NegativeInertia", words(kControl + "--inertia -1 2 3 --k 1 --kd 2 " + kRun),
                 "--inertia: every value must be > 0"},
        BadInput{"MissingInertiaValue", words(kControl + "--inertia 1 2 --k 1 --kd 2 " + kRun),
                 "--inertia"},
        BadInput{"ZeroK", words(kControl + "--inertia 1 2 3 --k 0 --kd 2 " + kRun),
                 "--k must be > 0"},
        BadInput{"NegativeKd", words(kControl + "--inertia 1 2 3 --k 1 --kd -2 " + kRun),
                 "--kd: every value must be > 0"},
        BadInput{"ZeroKdEntry", words(kControl + "--inertia 1 2 3 --k 1 --kd 2 0 1 " + kRun),
                 "--kd: every value must be > 0"},
        BadInput{"TwoKdValues", words(kControl + "--inertia 1 2 3 --k 1 --kd 2 1 " + kRun),
                 "--kd takes 1 number"},
        BadInput{"ZeroStep", words(kControl + kGains + "--step 0 --duration 1"),
                 "--step must be > 0"},
        BadInput{"ZeroDuration", words(kControl + kGains + "--step 0.01 --duration 0"),
                 "--duration must be > 0"},
        BadInput{"TooManySteps", words(kControl + kGains + "--step 0.01 --duration 2e5"),
                 "at most 1000000 are allowed"},
        BadInput{"ZeroAxis",
                 words("control --start axis-angle 0 0 0 350 --law plain " + kGains + kRun),
                 "--start: the axis of an axis-angle must be nonzero"},
        BadInput{"ZeroDesiredAxis",
                 words(kControl + kGains + kRun + "--desired axis-angle 0 0 0 10"),
                 "--desired: the axis of an axis-angle must be nonzero"},
        BadInput{"NaN", words(kControl + "--inertia 1 2 3 --k nan --kd 2 " + kRun),
                 "'nan' is not a finite number"},
        BadInput{"Inf", words(kControl + kGains + kRun + "--start-rates 0 inf 0"),
                 "'inf' is not a finite number"},
        BadInput{"UnknownLaw",
                 words("control --start axis-angle 0 0 1 350 --law fast " + kGains + kRun),
                 "unknown --law 'fast'; valid: plain, sign-eta"},
        BadInput{"MissingLaw", words("control --start axis-angle 0 0 1 350 " + kGains + kRun),
                 "--law is required"},
        BadInput{"FarFromUnitQuaternion",
                 words(kControl + kGains + kRun + "--desired quaternion 0 0 0 1.2"),
                 "the quaternion's norm is 1.2000000"},
        BadInput{"ZeroQuaternion", words(kControl + kGains + kRun + "--desired quaternion 0 0 0 0"),
                 "--desired: the zero quaternion is not a rotation"},
        BadInput{"UnknownKind", words(kControl + kGains + kRun + "--desired rodrigues 0 0 1 5"),
                 "--desired: unknown kind 'rodrigues'"},
        BadInput{"UnknownDesiredSequence",
                 words(kControl + kGains + kRun + "--desired euler:ZZX 1 2 3"),
                 "unknown Euler sequence 'ZZX'"},
        BadInput{"WrongCountForKind",
                 words(kControl + kGains + kRun + "--desired euler:ZYX 1 2 3 4"),
                 "--desired euler:ZYX takes 3 numbers, got 4"}),
    [](const auto& info) { return std::string(info.param.name); });

const std::string kInterpolate = "interpolate --from euler:ZYX 0 0 0 --to euler:ZYX 10 20 30 ";

INSTANTIATE_TEST_SUITE_P(
    Interpolate, SimulateBadInput,
    ::testing::Values(
        BadInput{"OneSample", words(kInterpolate + "--samples 1"), "--samples must be within [2"},
        BadInput{"TooManySamples", words(kInterpolate + "--samples 2000000"),
                 "--samples must be within"},
        BadInput{"SamplesNotANumber", words(kInterpolate + "--samples many"), "--samples"},
        BadInput{"MissingSamples", words(kInterpolate), "--samples is required"},
        BadInput{"MissingTo", words("interpolate --from euler:ZYX 0 0 0 --samples 5"),
                 "--to is required"},
        BadInput{"NotEuler",
                 words("interpolate --from axis-angle 0 0 1 --to euler:ZYX 1 2 3 --samples 5"),
                 "--from: unknown kind 'axis-angle'; valid: euler:SEQ A B C"},
        BadInput{"TwoSequences",
                 words("interpolate --from euler:ZYX 0 0 0 --to euler:XYZ 1 2 3 --samples 5"),
                 "--from and --to must be in the same sequence"},
        BadInput{"UnknownSequence",
                 words("interpolate --from euler:ZZX 0 0 0 --to euler:ZYX 1 2 3 --samples 5"),
                 "unknown Euler sequence 'ZZX'"},
        BadInput{"MissingAngle",
                 words("interpolate --from euler:ZYX 0 0 --to euler:ZYX 1 2 3 --samples 5"),
                 "--from"},
        BadInput{"NaN",
                 words("interpolate --from euler:ZYX 0 nan 0 --to euler:ZYX 1 2 3 "
                       "--samples 5"),
                 "'nan' is not a finite number"},
        BadInput{"CsvAndJson", words(kInterpolate + "--samples 5 --csv --json"), "excludes"}),
    [](const auto& info) { return std::string(info.param.name); });

const std::string kPlatform = "platform --path pitch-over ";

INSTANTIATE_TEST_SUITE_P(
    Platform, SimulateBadInput,
    ::testing::Values(
        BadInput{"UnknownPath", words("platform --path loop --step 0.01 --duration 1"),
                 "unknown --path 'loop'; valid: pitch-over, barrel-roll, tumble, rates"},
        BadInput{"MissingPath", words("platform --step 0.01 --duration 1"), "--path is required"},
        BadInput{"RatesWithoutOmega", words("platform --path rates --step 0.01 --duration 1"),
                 "--path rates needs --omega"},
        BadInput{"OmegaWithANamedPath", words(kPlatform + "--omega 1 2 3 " + kRun),
                 "--omega goes with --path rates only"},
        BadInput{"ZeroServoLimit", words(kPlatform + "--servo-limit 0 " + kRun),
                 "--servo-limit must be > 0"},
        BadInput{"StepTooCoarse", words(kPlatform + "--step 0.5 --duration 1"),
                 "--step must be at most 0.1 s"},
        BadInput{"ZeroStep", words(kPlatform + "--step 0 --duration 1"), "--step must be > 0"},
        BadInput{"NaN", words(kPlatform + "--servo-limit nan " + kRun),
                 "'nan' is not a finite number"},
        BadInput{"MissingOmegaValue",
                 words("platform --path rates --omega 1 2 --step 0.01 --duration 1"), "--omega"},
        BadInput{"CsvAndJson", words(kPlatform + kRun + "--csv --json"), "excludes"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Simulate, HelpListsTheCommandsAndTheirColumns) {
  const CommandResult r = runCommand(GIMBAL_LAB_EXE, {"simulate", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("rates"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("control"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("interpolate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("platform"), std::string::npos) << r.out;
  for (const char* command : {"rates", "control", "interpolate", "platform"}) {
    const CommandResult help = runCommand(GIMBAL_LAB_EXE, {"simulate", command, "--help"});
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_NE(help.out.find("COLUMNS"), std::string::npos) << help.out;
  }
  const CommandResult top = runCommand(GIMBAL_LAB_EXE, {"--help"});
  EXPECT_NE(top.out.find("simulate"), std::string::npos);
}

}  // namespace
}  // namespace gimbal
