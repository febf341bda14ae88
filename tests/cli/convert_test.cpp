// `gimbal-lab convert`, run as a real process: exit codes, messages, and JSON that
// matches the core library.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "convert_support.hpp"
#include "core/euler.hpp"
#include "core/matrix.hpp"
#include "core/quaternion.hpp"

namespace gimbal {
namespace {

using namespace test;

TEST(Convert, SeedsWorkedExampleFromTheSlide) {
  std::vector<std::string> args = {"--from", "matrix", "--to", "quaternion", "--json"};
  args.insert(args.end(), kSlideMatrix.begin(), kSlideMatrix.end());
  const CommandResult r = convert(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto q = nlohmann::json::parse(r.out).at("quaternion");
  // docs/math.md §3, worked example: ε = (0.5, 0, 0, 0.87) to two decimals.
  const double expected[] = {0.5, 0.0, 0.0, 0.87};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(q[i].get<double>(), expected[i], 0.005) << i;
  // The slide matrix is off orthonormal by ~0.007: accepted, with a warning saying so.
  EXPECT_NE(r.err.find("off orthonormal by 0.0069"), std::string::npos) << r.err;
  EXPECT_EQ(lineCount(r.err), 1u);
}

TEST(Convert, PlainOutputNamesTheBranchAndTheExactAnswer) {
  const CommandResult r =
      convert({"--from", "axis-angle", "--to", "quaternion", "1", "0", "0", "60"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("0.5000000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.8660254"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("branch eps4"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Convert, GimbalLockSaysWhichCombinationIsDetermined) {
  // docs/math.md §1 at β = +90°, α = 40°, γ = 15°: only α−γ = 25° is determined.
  auto j = convertJson({"--from", "euler:ZYX", "--to", "euler:ZYX", "40", "90", "15"});
  const auto& e = j.at("euler");
  EXPECT_EQ(e.at("seq"), "ZYX");
  EXPECT_TRUE(e.at("gimbal_lock").get<bool>());
  EXPECT_EQ(e.at("determined").at("combination"), "alpha-gamma");
  EXPECT_NEAR(e.at("determined").at("value").get<double>(), 25.0, 1e-9);
  EXPECT_NEAR(e.at("angles")[2].get<double>(), 0.0, 1e-12);  // the member with γ = 0

  j = convertJson({"--from", "euler:ZYX", "--to", "euler:ZYX", "40", "-90", "15"});
  EXPECT_EQ(j.at("euler").at("determined").at("combination"), "alpha+gamma");
  EXPECT_NEAR(j.at("euler").at("determined").at("value").get<double>(), 55.0, 1e-9);

  const CommandResult plain =
      convert({"--from", "euler:ZYX", "--to", "euler:ZYX", "40", "90", "15"});
  EXPECT_NE(plain.out.find("GIMBAL LOCK: only α−γ = 25.0000000° is determined"), std::string::npos)
      << plain.out;
}

TEST(Convert, JsonHoldsOnlyTheRequestedKeysAndMatchesTheLibrary) {
  const auto j = convertJson(
      {"--from", "euler:zyx", "--to", "matrix,quaternion,axis-angle", "-30", "10", "5"});
  EXPECT_EQ(j.size(), 3u);
  EXPECT_FALSE(j.contains("euler"));

  const auto seq = *EulerSequence::parse("zyx");
  const Eigen::Matrix3d R =
      eulerToMatrix(seq, Eigen::Vector3d(deg2rad(-30), deg2rad(10), deg2rad(5)));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["matrix"][r][c].get<double>(), R(r, c), 1e-15);
  }
  const Eigen::Vector4d q = fromActiveRobust(R).params.toVector();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(j["quaternion"][i].get<double>(), q[i], 1e-15);
  const auto aa = fromActiveRobust(R).params.toAxisAngle();
  EXPECT_NEAR(j["axis_angle"]["angle"].get<double>(), rad2deg(aa.angle), 1e-12);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(j["axis_angle"]["axis"][i].get<double>(), aa.axis[i], 1e-15);
  }
}

TEST(Convert, AllListsEveryRepresentationAndEverySequence) {
  const auto j =
      convertJson({"--from", "quaternion", "--normalize", "--to", "all", "1", "2", "3", "4"});
  ASSERT_TRUE(j.contains("matrix") && j.contains("quaternion") && j.contains("axis_angle"));
  ASSERT_EQ(j.at("euler").size(), 24u);
  // The equivalents of all 24 sequences, each at the angles "euler" gives (tests/peers
  // evaluates their code).
  ASSERT_EQ(j.at("equivalents").at("euler").size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(j["equivalents"]["euler"][i]["seq"], j["euler"][i]["seq"]);
    EXPECT_EQ(j["equivalents"]["euler"][i]["angles"], j["euler"][i]["angles"]);
  }
  const Eigen::Matrix3d R =
      EulerParams::fromVector(Eigen::Vector4d(1, 2, 3, 4).normalized()).toActive();
  for (const auto& e : j.at("euler")) {
    const auto seq = *EulerSequence::parse(e.at("seq").get<std::string>());
    const Eigen::Vector3d a(deg2rad(e["angles"][0].get<double>()),
                            deg2rad(e["angles"][1].get<double>()),
                            deg2rad(e["angles"][2].get<double>()));
    EXPECT_LT((eulerToMatrix(seq, a) - R).cwiseAbs().maxCoeff(), 1e-9) << seq.name();
  }
}

TEST(Convert, PassiveReadsAndPrintsTheTranspose) {
  const auto active = convertJson({"--from", "axis-angle", "--to", "matrix", "0", "0", "1", "30"});
  const auto passive =
      convertJson({"--from", "axis-angle", "--to", "matrix", "--passive", "0", "0", "1", "30"});
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_EQ(active["matrix"][r][c], passive["matrix"][c][r]);
  }
  // A passive matrix read back gives the same quaternion as the active one.
  std::vector<std::string> args = {"--from", "matrix", "--passive", "--to", "quaternion"};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) args.push_back(passive["matrix"][r][c].dump());
  }
  const auto q = convertJson(args).at("quaternion");
  EXPECT_NEAR(q[2].get<double>(), std::sin(deg2rad(15)), 1e-15);
  EXPECT_NEAR(q[3].get<double>(), std::cos(deg2rad(15)), 1e-15);
}

TEST(Convert, ScalarFirstAndRadians) {
  const auto j =
      convertJson({"--from", "quaternion", "--scalar-first", "--radians", "--to", "axis-angle",
                   std::to_string(std::cos(0.25)), "0", std::to_string(std::sin(0.25)), "0"});
  EXPECT_NEAR(j["axis_angle"]["angle"].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(j["axis_angle"]["axis"][1].get<double>(), 1.0, 1e-12);
}

TEST(Convert, SlightlyOffQuaternionIsNormalisedWithAWarning) {
  const CommandResult r =
      convert({"--from", "quaternion", "--to", "quaternion", "--json", "0", "0", "0", "1.005"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("normalising"), std::string::npos) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["quaternion"][3].get<double>(), 1.0, 1e-15);
}

TEST(Convert, LargeDeviationsNeedTheRepairFlags) {
  const std::vector<std::string> far = {"1", "0", "0", "0", "0.5", "-0.9", "0", "0.9", "0.5"};
  std::vector<std::string> args = {"--from", "matrix", "--to", "quaternion"};
  args.insert(args.end(), far.begin(), far.end());
  EXPECT_EQ(convert(args).exitCode, 2);
  args.push_back("--orthonormalize");
  EXPECT_EQ(convert(args).exitCode, 0);

  EXPECT_EQ(convert({"--from", "quaternion", "--to", "matrix", "0", "0", "0", "2"}).exitCode, 2);
  EXPECT_EQ(convert({"--from", "quaternion", "--to", "matrix", "--normalize", "0", "0", "0", "2"})
                .exitCode,
            0);
}

TEST(Convert, DoubleDashEndsTheOptions) {
  const CommandResult r =
      convert({"--from", "euler:ZYX", "--to", "matrix", "--json", "--", "-.5", "-1e-3", "-30"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Eigen::Matrix3d R = eulerToMatrix(
      *EulerSequence::parse("ZYX"), Eigen::Vector3d(deg2rad(-0.5), deg2rad(-1e-3), deg2rad(-30)));
  EXPECT_LT(maxAbsDiff(matrixOf(nlohmann::json::parse(r.out)), R), 1e-15);
}

// Issue 13: the help's own scalar-first example is off by ~4e-8, which 7 decimals showed as
// "off by 0.0000000".
TEST(Convert, SmallDeviationsAreShownInScientificNotation) {
  const std::vector<std::string> example = {"--from", "quaternion", "--scalar-first", "--to",
                                            "matrix", "--passive",  "0.9659258",      "0",
                                            "0",      "0.2588190"};
  std::string exampleLine;
  for (const auto& a : example) exampleLine += (exampleLine.empty() ? "" : " ") + a;
  EXPECT_NE(runCommand(GIMBAL_LAB_EXE, {"convert", "--help"}).out.find(exampleLine),
            std::string::npos);

  const CommandResult r = convert(example);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.find("0.0000000"), std::string::npos) << r.err;
  const std::size_t at = r.err.find("off by ");
  ASSERT_NE(at, std::string::npos) << r.err;
  const double shown = std::stod(r.err.substr(at + 7));
  const double deviation = std::abs(std::hypot(0.9659258, 0.2588190) - 1.0);
  EXPECT_NEAR(shown, deviation, 0.01 * deviation) << r.err;
  EXPECT_NE(r.err.find("e-08"), std::string::npos) << r.err;
}

// Issue 13: "second" is the other regular solution, (α+180°, 180°−β, γ+180°) for Z-Y-X.
TEST(Convert, SecondSolutionReconstructsTheMatrixForAllSequences) {
  std::mt19937_64 rng(24);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond peer = Eigen::Quaterniond::UnitRandom();
    std::vector<std::string> args = {"--from", "quaternion", "--to", "all"};
    for (double c : {peer.x(), peer.y(), peer.z(), peer.w()}) args.push_back(exact(c));
    const auto j = convertJson(args);
    const Eigen::Matrix3d R = peer.toRotationMatrix();
    ASSERT_LT(maxAbsDiff(matrixOf(j), R), 1e-15);
    ASSERT_EQ(j.at("euler").size(), 24u);
    for (const auto& e : j.at("euler")) {
      const auto seq = *EulerSequence::parse(e.at("seq").get<std::string>());
      ASSERT_FALSE(e.at("gimbal_lock").get<bool>()) << seq.name();
      const Eigen::Vector3d first = radiansOf(e.at("angles")), second = radiansOf(e.at("second"));
      EXPECT_LT(maxAbsDiff(eulerToMatrix(seq, second), R), 1e-12) << seq.name();
      EXPECT_GT((first - second).cwiseAbs().maxCoeff(), 1.0) << seq.name();  // a different triple
    }
  }
  // Z-Y-X in docs/math.md §1's form: (α+180°, 180°−β, γ+180°), wrapped into (−180°, 180°].
  const auto zyx =
      convertJson({"--from", "euler:ZYX", "--to", "euler:ZYX", "40", "10", "15"}).at("euler");
  EXPECT_NEAR(zyx.at("second")[0].get<double>(), 40.0 + 180.0 - 360.0, 1e-12);
  EXPECT_NEAR(zyx.at("second")[1].get<double>(), 180.0 - 10.0, 1e-12);
  EXPECT_NEAR(zyx.at("second")[2].get<double>(), 15.0 + 180.0 - 360.0, 1e-12);
}

TEST(Convert, SecondSolutionIsNullExactlyAtLock) {
  struct Case {
    std::vector<std::string> args;
    std::vector<std::string> locked;
  };
  // Z-Y-X at β = 90° locks ZYX and its reverse xyz. Z-X-Z at β = 0 is a turn about z alone,
  // which locks both proper sequences about z, ZXZ and ZYZ, and their reverses.
  const Case cases[] = {
      {{"--from", "euler:ZYX", "--to", "all", "40", "90", "15"}, {"ZYX", "xyz"}},
      {{"--from", "euler:ZXZ", "--to", "all", "40", "0", "15"}, {"ZXZ", "zxz", "ZYZ", "zyz"}}};
  for (const Case& c : cases) {
    // Held by name: a range-for over convertJson(...).at(...) would outlive the document.
    const auto result = convertJson(c.args);
    for (const auto& e : result.at("euler")) {
      const std::string name = e.at("seq");
      const bool lock = std::find(c.locked.begin(), c.locked.end(), name) != c.locked.end();
      EXPECT_EQ(e.at("gimbal_lock").get<bool>(), lock) << c.args[1] << " " << name;
      EXPECT_EQ(e.at("second").is_null(), lock) << c.args[1] << " " << name;
    }
  }
}

TEST(Convert, PlainOutputPrintsTheSecondSolution) {
  const CommandResult regular =
      convert({"--from", "euler:ZYX", "--to", "euler:ZYX", "40", "10", "15"});
  ASSERT_EQ(regular.exitCode, 0) << regular.err;
  const std::size_t line = regular.out.find("  or ");
  ASSERT_NE(line, std::string::npos) << regular.out;
  std::istringstream numbers(regular.out.substr(line + 5));
  Eigen::Vector3d second;
  numbers >> second[0] >> second[1] >> second[2];
  EXPECT_NE(regular.out.find("(the second solution)", line), std::string::npos) << regular.out;
  const EulerSequence zyx = *EulerSequence::parse("ZYX");
  EXPECT_LT(maxAbsDiff(eulerToMatrix(zyx, second * deg2rad(1.0)),
                       eulerToMatrix(zyx, Eigen::Vector3d(40, 10, 15) * deg2rad(1.0))),
            1e-6);
  const CommandResult locked =
      convert({"--from", "euler:ZYX", "--to", "euler:ZYX", "40", "90", "15"});
  EXPECT_EQ(locked.out.find("second solution"), std::string::npos) << locked.out;
}

struct BadInput {
  const char* name;
  std::vector<std::string> args;
  const char* messagePart;
  friend void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }
};

class ConvertBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ConvertBadInput, OneLineOnStderrExit2NothingOnStdout) {
  const CommandResult r = convert(GetParam().args);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find(GetParam().messagePart), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ConvertBadInput,
    ::testing::Values(
        BadInput{"WrongCount", {"--from", "euler:ZYX", "--to", "matrix", "1", "2"}, "takes 3"},
        BadInput{"NotANumber",
                 {"--from", "euler:ZYX", "--to", "matrix", "1", "x", "3"},
                 "'x' is not a number"},
        BadInput{"NaN", {"--from", "euler:ZYX", "--to", "matrix", "1", "nan", "3"}, "finite"},
        BadInput{"Inf", {"--from", "euler:ZYX", "--to", "matrix", "1", "2", "-inf"}, "finite"},
        BadInput{"UnknownKind",
                 {"--from", "rodrigues", "--to", "matrix", "1", "2", "3"},
                 "valid: matrix, euler:SEQ, quaternion, axis-angle"},
        BadInput{"UnknownTarget",
                 {"--from", "euler:ZYX", "--to", "matrix,foo", "1", "2", "3"},
                 "unknown kind 'foo'"},
        BadInput{"UnknownSequence",
                 {"--from", "euler:ZZY", "--to", "matrix", "1", "2", "3"},
                 "XYZ XZY YXZ YZX ZXY ZYX XYX XZX YXY YZY ZXZ ZYZ xyz"},
        BadInput{"EquivalentsAsInput",
                 {"--from", "equivalents", "--to", "matrix", "1", "2", "3"},
                 "equivalents is an output kind"},
        BadInput{"EquivalentsUnknownSequence",
                 {"--from", "euler:ZYX", "--to", "equivalents:ZZX", "1", "2", "3"},
                 "unknown Euler sequence 'ZZX'"},
        BadInput{"MixedCaseSequence",
                 {"--from", "euler:Zyx", "--to", "matrix", "1", "2", "3"},
                 "unknown Euler sequence 'Zyx'"},
        BadInput{"Reflection",
                 {"--from", "matrix", "--to", "quaternion", "-1", "0", "0", "0", "1", "0", "0", "0",
                  "1"},
                 "a reflection, not a rotation"},
        BadInput{
            "Singular",
            {"--from", "matrix", "--to", "quaternion", "0", "0", "0", "0", "0", "0", "0", "0", "0"},
            "a reflection, not a rotation"},
        BadInput{"ZeroQuaternion",
                 {"--from", "quaternion", "--to", "matrix", "0", "0", "0", "0"},
                 "zero quaternion"},
        BadInput{
            "ZeroAxis", {"--from", "axis-angle", "--to", "matrix", "0", "0", "0", "10"}, "nonzero"},
        BadInput{"MissingTo", {"--from", "matrix"}, "--to is required"},
        BadInput{"TooLargeForADouble",
                 {"--from", "axis-angle", "--to", "matrix", "1", "0", "0", "1e400"},
                 "'1e400' is too large"},
        BadInput{"NumberThatLooksLikeAnOption",
                 {"--from", "euler:ZYX", "--to", "matrix", "-.5", "2", "3"},
                 "'-.5' looks like an option; put the numbers after --"},
        BadInput{"InfAfterDoubleDash",
                 {"--from", "euler:ZYX", "--to", "matrix", "--", "1", "2", "-inf"},
                 "'-inf' is not a finite number"},
        BadInput{"UnderflowedAxisIsZero",
                 {"--from", "axis-angle", "--to", "matrix", "1e-400", "0", "0", "10"},
                 "nonzero"},
        BadInput{"TinyQuaternionNeedsNormalize",
                 {"--from", "quaternion", "--to", "matrix", "1e-300", "0", "0", "0"},
                 "norm is 1.00e-300, not 1; pass --normalize"},
        BadInput{"TinyReflection",
                 {"--from", "matrix", "--to", "quaternion", "--orthonormalize", "-1e-160", "0", "0",
                  "0", "1e-160", "0", "0", "0", "1e-160"},
                 "a reflection, not a rotation"},
        BadInput{"HugeReflection",
                 {"--from", "matrix", "--to", "quaternion", "--orthonormalize", "-1e200", "0", "0",
                  "0", "1e200", "0", "0", "0", "1e200"},
                 "a reflection, not a rotation"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Convert, HelpDocumentsKindsAndTheWorkedExample) {
  const CommandResult r = runCommand(GIMBAL_LAB_EXE, {"convert", "--help"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("1 0 0  0 0.5 -0.87  0 0.87 0.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--scalar-first"), std::string::npos);
  const CommandResult top = runCommand(GIMBAL_LAB_EXE, {"--help"});
  EXPECT_EQ(top.exitCode, 0);
  EXPECT_NE(top.out.find("convert"), std::string::npos);
}

}  // namespace
}  // namespace gimbal

namespace gimbal {
namespace {

using namespace test;

Eigen::Matrix3d about(int axis, double degrees) {
  return Eigen::AngleAxisd(deg2rad(degrees), Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// --to steps: Z-Y-X turn by turn against Eigen's AngleAxisd products, the quaternion as built
// factor by factor, and at β = 90° turn 3's axis on turn 1's.
TEST(ConvertSteps, EachTurnIsEigensProductSoFar) {
  const nlohmann::json j = convertJson({"--from", "euler:ZYX", "--to", "steps", "40", "90", "15"});
  const nlohmann::json& turns = j.at("steps").at("turns");
  ASSERT_EQ(turns.size(), 3u);
  const Eigen::Matrix3d expected[3] = {about(2, 40), about(2, 40) * about(1, 90),
                                       about(2, 40) * about(1, 90) * about(0, 15)};
  const char* names[3] = {"z", "y′", "x″"};
  for (std::size_t k = 0; k < 3; ++k) {
    const Eigen::Matrix3d R = matrixOf(turns[k]);
    EXPECT_TRUE(R.isApprox(expected[k], 1e-12)) << k;
    const EulerParams p = EulerParams::fromVector(quaternionOf(turns[k]));
    EXPECT_TRUE(p.toActive().isApprox(R, 1e-12)) << k;
    EXPECT_EQ(turns[k].at("about"), names[k]);
  }
  // Turn 3 is about x″ = R2·e_x = −z at the lock: on turn 1's axis.
  const auto& x2 = turns[2].at("axis");
  EXPECT_NEAR(x2[2].get<double>(), -1.0, 1e-12);
  EXPECT_NEAR(j.at("steps").at("third_from_first").get<double>(), 0.0, 1e-9);
  const CommandResult text = convert({"--from", "euler:ZYX", "--to", "steps", "40", "90", "15"});
  EXPECT_NE(text.out.find("gimbal lock, turns 1 and 3 act as one"), std::string::npos) << text.out;
}

// steps:SEQ of any input turns by the angles euler:SEQ reads off it; the extrinsic twin
// passes other frames and ends on the same body.
TEST(ConvertSteps, OfAnySequenceAndTheExtrinsicTwin) {
  const nlohmann::json zyx =
      convertJson({"--from", "euler:xyz", "--to", "steps:ZYX", "30", "60", "40"});
  EXPECT_EQ(zyx.at("steps").at("seq"), "ZYX");
  EXPECT_NEAR(zyx.at("steps").at("angles")[0].get<double>(), 40.0, 1e-9);
  EXPECT_NEAR(zyx.at("steps").at("third_from_first").get<double>(), 30.0, 1e-9);
  const nlohmann::json xyz =
      convertJson({"--from", "euler:xyz", "--to", "steps", "30", "60", "40"});
  const auto& a = zyx.at("steps").at("turns");
  const auto& b = xyz.at("steps").at("turns");
  EXPECT_TRUE(matrixOf(b[0]).isApprox(about(0, 30), 1e-12));  // about the fixed x
  EXPECT_TRUE(matrixOf(b[1]).isApprox(about(1, 60) * about(0, 30), 1e-12));
  EXPECT_FALSE(matrixOf(a[1]).isApprox(matrixOf(b[1]), 1e-3));
  EXPECT_TRUE(matrixOf(a[2]).isApprox(matrixOf(b[2]), 1e-12));
}

TEST(ConvertSteps, WithoutASequenceItIsAOneLineError) {
  const CommandResult r =
      convert({"--from", "matrix", "--to", "steps", "1", "0", "0", "0", "1", "0", "0", "0", "1"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("steps needs --from euler:SEQ"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

// Euler's theorem on the numbers: the axis is R's eigenvector of eigenvalue 1, and
// trace R = 1 + 2 cos φ.
TEST(ConvertAxisAngle, TheAxisIsTheEigenvectorOfEigenvalueOne) {
  const nlohmann::json j =
      convertJson({"--from", "euler:ZYX", "--to", "axis-angle,matrix", "40", "60", "30"});
  const Eigen::Matrix3d R = matrixOf(j);
  const auto& aa = j.at("axis_angle");
  const Eigen::Vector3d a(aa.at("axis")[0].get<double>(), aa.at("axis")[1].get<double>(),
                          aa.at("axis")[2].get<double>());
  EXPECT_LT((R * a - a).norm(), 1e-12);
  EXPECT_LT(aa.at("eigen_residual").get<double>(), 1e-12);
  EXPECT_NEAR(aa.at("trace").get<double>(), R.trace(), 1e-15);
  EXPECT_NEAR(R.trace(), 1 + 2 * std::cos(deg2rad(aa.at("angle").get<double>())), 1e-12);
  // Eigen's own eigen-decomposition finds the same axis for eigenvalue 1.
  const Eigen::EigenSolver<Eigen::Matrix3d> solver(R);
  bool found = false;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(solver.eigenvalues()[i] - 1.0) > 1e-9) continue;
    const Eigen::Vector3d v = solver.eigenvectors().col(i).real().normalized();
    EXPECT_NEAR(std::abs(v.dot(a)), 1.0, 1e-9);
    found = true;
  }
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace gimbal
