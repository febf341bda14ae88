// `gimbal-lab simulate rates` and `simulate control`, run as real processes: CSV and JSON
// that match the core library called here directly, the lessons' numbers, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/attitude.hpp"
#include "core/interpolation.hpp"
#include "core/platform.hpp"
#include "core/rate_comparison.hpp"
#include "run_command.hpp"

namespace gimbal {
namespace {

using test::CommandResult;
using test::runCommand;

CommandResult simulate(std::vector<std::string> args) {
  args.insert(args.begin(), "simulate");
  return runCommand(GIMBAL_LAB_EXE, args);
}

// "a b c" → {"a", "b", "c"}, to write a command line as it is typed.
std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string word; ss >> word;) out.push_back(word);
  return out;
}

std::size_t lineCount(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

nlohmann::json simulateJson(std::vector<std::string> args) {
  args.push_back("--json");
  const CommandResult r = simulate(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return nlohmann::json::parse(r.out);
}

// A CSV table: the header's names and the rows, each cell as text.
struct Csv {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  const std::string& cell(std::size_t row, const std::string& column) const {
    const auto it = std::find(columns.begin(), columns.end(), column);
    EXPECT_NE(it, columns.end()) << column;
    return rows.at(row).at(static_cast<std::size_t>(it - columns.begin()));
  }
  double number(std::size_t row, const std::string& column) const {
    return std::strtod(cell(row, column).c_str(), nullptr);
  }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();  // a trailing empty cell
  return cells;
}

Csv simulateCsv(const std::vector<std::string>& args) {
  const CommandResult r = simulate(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  Csv csv;
  std::stringstream ss(r.out);
  std::string line;
  std::getline(ss, line);
  csv.columns = split(line);
  while (std::getline(ss, line)) {
    csv.rows.push_back(split(line));
    EXPECT_EQ(csv.rows.back().size(), csv.columns.size()) << line;
  }
  return csv;
}

// The printed digits read back as the library's double; the unit conversions may round.
void expectClose(double printed, double library, const std::string& what) {
  EXPECT_NEAR(printed, library, 1e-12 * std::max(1.0, std::abs(library))) << what;
}

std::vector<double> numbers(const nlohmann::json& array) {
  return array.get<std::vector<double>>();
}

// --- simulate rates ---------------------------------------------------------------------------

RateComparison rateSettings(const Eigen::Vector3d& omegaDeg, const std::string& seq,
                            const Eigen::Vector3d& startDeg, double h) {
  RateComparison s;
  s.omega = omegaDeg * deg2rad(1.0);
  s.sequence = *EulerSequence::parse(seq);
  s.startAngles = startDeg * deg2rad(1.0);
  s.step = h;
  return s;
}

// The header as the README documents it.
const std::vector<std::string> kRateColumns = split(
    "t,q_ref_1,q_ref_2,q_ref_3,q_ref_4,q_rk4_1,q_rk4_2,q_rk4_3,q_rk4_4,"
    "euler_int_a,euler_int_b,euler_int_c,euler_ref_a,euler_ref_b,euler_ref_c,"
    "rate_a,rate_b,rate_c,beta,err_rk4_deg,err_euler_deg,lock,euler_failed");

TEST(SimulateRates, CsvMatchesTheLibrary) {
  // Passing 0.01° from β = 90° with a coarse step (the README's example).
  const Csv csv =
      simulateCsv(words("rates --omega 0.01 10 0.01 --start ZYX 0 80 0 --step 0.1 --duration 2"));
  EXPECT_EQ(csv.columns, kRateColumns);
  ASSERT_EQ(csv.rows.size(), 21u);
  RateStepper lib(rateSettings({0.01, 10, 0.01}, "ZYX", {0, 80, 0}, 0.1));
  for (std::size_t n = 0; n < csv.rows.size(); ++n) {
    if (n > 0) lib.step();
    const RateSample s = lib.sample();
    const std::string at = "row " + std::to_string(n);
    expectClose(csv.number(n, "t"), s.t, at);
    for (int i = 0; i < 4; ++i) {
      const std::string k = std::to_string(i + 1);
      expectClose(csv.number(n, "q_ref_" + k), s.reference.toVector()[i], at);
      expectClose(csv.number(n, "q_rk4_" + k), s.rk4.toVector()[i], at);
    }
    for (int i = 0; i < 3; ++i) {
      const std::string k(1, "abc"[i]);
      expectClose(csv.number(n, "euler_int_" + k), rad2deg(s.eulerIntegrated[i]), at);
      expectClose(csv.number(n, "euler_ref_" + k), rad2deg(s.referenceEuler.angles[i]), at);
      ASSERT_TRUE(s.referenceRates);
      expectClose(csv.number(n, "rate_" + k), rad2deg((*s.referenceRates)[i]), at);
    }
    expectClose(csv.number(n, "beta"), rad2deg(s.beta()), at);
    expectClose(csv.number(n, "err_rk4_deg"), s.errRk4Deg, at);
    expectClose(csv.number(n, "err_euler_deg"), s.errEulerDeg, at);
    EXPECT_EQ(csv.cell(n, "lock"), "0");
    EXPECT_EQ(csv.cell(n, "euler_failed"), "0");
  }
  // The lesson in the last row: degrees of Euler error, none for the quaternion.
  EXPECT_GT(csv.number(20, "err_euler_deg"), 1.0);
  EXPECT_LT(csv.number(20, "err_rk4_deg"), 1e-8);
}

TEST(SimulateRates, JsonThroughTheLockHasNoRatesThereAndFailsTheEulerIntegration) {
  // Pure pitch from ZYX (0, 80°, 0) at 10°/s reaches β = 90° at t = 1 s.
  const auto j = simulateJson(
      words("rates --omega 0 10 0 --start ZYX 0 80 0 --step 0.01 --duration 1.5 --every 10"));
  const auto& samples = j.at("samples");
  ASSERT_EQ(samples.size(), 16u);
  RateStepper lib(rateSettings({0, 10, 0}, "ZYX", {0, 80, 0}, 0.01));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    lib.advanceTo(static_cast<long>(10 * i));
    const RateSample s = lib.sample();
    const auto& x = samples[i];
    const std::string at = "t = " + x.at("t").dump();
    expectClose(x.at("t").get<double>(), s.t, at);
    const std::vector<double> qRef = numbers(x.at("q_ref")), qRk4 = numbers(x.at("q_rk4"));
    const std::vector<double> eInt = numbers(x.at("euler_int")), eRef = numbers(x.at("euler_ref"));
    for (int k = 0; k < 4; ++k) {
      expectClose(qRef[k], s.reference.toVector()[k], at);
      expectClose(qRk4[k], s.rk4.toVector()[k], at);
    }
    for (int k = 0; k < 3; ++k) {
      expectClose(eInt[k], rad2deg(s.eulerIntegrated[k]), at);
      expectClose(eRef[k], rad2deg(s.referenceEuler.angles[k]), at);
    }
    EXPECT_EQ(x.at("lock").get<bool>(), s.referenceAtLock()) << at;
    EXPECT_EQ(x.at("rate").is_null(), !s.referenceRates) << at;
    EXPECT_EQ(x.at("euler_failed").get<bool>(), s.eulerFailedAt.has_value()) << at;
    expectClose(x.at("err_euler_deg").get<double>(), s.errEulerDeg, at);
  }
  // At t = 1 s: the reference at lock, so no rates; the Euler integration stopped at 0.99 s.
  EXPECT_TRUE(samples[10].at("lock").get<bool>());
  EXPECT_TRUE(samples[10].at("rate").is_null());
  EXPECT_TRUE(samples[10].at("euler_failed").get<bool>());
  EXPECT_FALSE(samples[9].at("euler_failed").get<bool>());
  // Frozen since 0.99 s while the reference pitches on at 10°/s.
  EXPECT_NEAR(samples[15].at("err_euler_deg").get<double>(), 10.0 * (1.5 - 0.99), 1e-9);
}

TEST(SimulateRates, LockRowsHaveEmptyRateCells) {
  const Csv csv = simulateCsv(
      words("rates --omega 0 10 0 --start ZYX 0 80 0 --step 0.01 --duration 1 --every 100"));
  ASSERT_EQ(csv.rows.size(), 2u);
  EXPECT_EQ(csv.cell(1, "lock"), "1");
  for (const char* c : {"rate_a", "rate_b", "rate_c"}) EXPECT_EQ(csv.cell(1, c), "") << c;
  EXPECT_NE(csv.cell(0, "rate_b"), "");
}

TEST(SimulateRates, RadiansInAndOut) {
  const auto j = simulateJson(words(
      "rates --radians --omega 0.2 -0.1 0.4 --start zxz 0.3 1.1 -0.5 --step 0.02 --duration 1"));
  RateComparison s;
  s.omega = Eigen::Vector3d(0.2, -0.1, 0.4);
  s.sequence = *EulerSequence::parse("zxz");
  s.startAngles = Eigen::Vector3d(0.3, 1.1, -0.5);
  s.step = 0.02;
  const RateSample last = simulateRatesTo(s, 50);
  const auto& x = j.at("samples").back();
  const std::vector<double> eInt = numbers(x.at("euler_int")), rates = numbers(x.at("rate"));
  for (int k = 0; k < 3; ++k) {
    expectClose(eInt[k], last.eulerIntegrated[k], "euler_int");
    expectClose(rates[k], (*last.referenceRates)[k], "rate");
  }
  expectClose(x.at("beta").get<double>(), last.beta(), "beta");
  // The first sample is the start, as typed.
  const std::vector<double> start = numbers(j.at("samples")[0].at("euler_int"));
  EXPECT_EQ(start, (std::vector<double>{0.3, 1.1, -0.5}));
}

TEST(SimulateRates, EveryNthStepThenTheLast) {
  // 1.05 s in steps of 0.1 s is 11 steps (the last overshoots to 1.1 s); every 4th: 0, 4, 8, 11.
  const Csv csv = simulateCsv(
      words("rates --omega 1 2 3 --start XYZ 0 0 0 --step 0.1 --duration 1.05 --every 4"));
  ASSERT_EQ(csv.rows.size(), 4u);
  const double times[] = {0.0, 0.4, 0.8, 1.1};
  for (std::size_t n = 0; n < 4; ++n) EXPECT_NEAR(csv.number(n, "t"), times[n], 1e-12) << n;
}

// --- simulate control -------------------------------------------------------------------------

const std::vector<std::string> kControlColumns = split(
    "t,q_1,q_2,q_3,q_4,q_e_1,q_e_2,q_e_3,q_e_4,omega_1,omega_2,omega_3,u_1,u_2,u_3,"
    "V,V_dot,eta_e,angle_turned_deg");

const std::vector<std::string> kUnwinding = words(
    "control --inertia 1 2 3 --k 1 --kd 2 --start axis-angle 0 0 1 350 --step 0.01 --duration 40");

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

RigidBody lessonBody() {
  RigidBody body;
  body.inertia = Eigen::Vector3d(1, 2, 3).asDiagonal();
  return body;
}

TEST(SimulateControl, CsvMatchesTheLibrary) {
  const std::vector<std::string> args = words(
      "control --inertia 1 2 3 --k 1.5 --kd 2 1 3 --start euler:ZYX 30 -20 45 "
      "--start-rates 0.1 -0.2 0.3 --desired axis-angle 1 1 0 40 --law plain "
      "--step 0.01 --duration 5 --every 25");
  const Csv csv = simulateCsv(args);
  EXPECT_EQ(csv.columns, kControlColumns);
  ASSERT_EQ(csv.rows.size(), 21u);

  AttitudeController c;
  c.k = 1.5;
  c.Kd = Eigen::Vector3d(2, 1, 3).asDiagonal();
  c.desired = EulerParams::fromAxisAngle(Eigen::Vector3d(1, 1, 0), deg2rad(40));
  AttitudeState start;
  start.q = fromEuler(*EulerSequence::parse("ZYX"), Eigen::Vector3d(30, -20, 45) * deg2rad(1.0));
  start.omega = Eigen::Vector3d(0.1, -0.2, 0.3);
  AttitudeSimulation lib(lessonBody(), c, start, 0.01);
  for (std::size_t n = 0; n < csv.rows.size(); ++n) {
    while (lib.stepIndex() < static_cast<long>(25 * n)) lib.step();
    const SimulationSample& s = lib.sample();
    const std::string at = "row " + std::to_string(n);
    expectClose(csv.number(n, "t"), s.t, at);
    for (int i = 0; i < 4; ++i) {
      const std::string k = std::to_string(i + 1);
      expectClose(csv.number(n, "q_" + k), s.state.q.toVector()[i], at);
      expectClose(csv.number(n, "q_e_" + k), s.qe.toVector()[i], at);
    }
    for (int i = 0; i < 3; ++i) {
      const std::string k = std::to_string(i + 1);
      expectClose(csv.number(n, "omega_" + k), s.state.omega[i], at);
      expectClose(csv.number(n, "u_" + k), s.torque[i], at);
    }
    expectClose(csv.number(n, "V"), s.V, at);
    expectClose(csv.number(n, "V_dot"), s.Vdot, at);
    expectClose(csv.number(n, "eta_e"), s.qe.eta, at);
    expectClose(csv.number(n, "angle_turned_deg"), rad2deg(s.angleTurned), at);
  }
}

TEST(SimulateControl, UnwindingThroughTheCli) {
  // §5: from 350° about z, the plain law turns the long way, sign(η_e) the short way; both
  // settle within 0.1° by 40 s.
  const auto plain = simulateJson(with(kUnwinding, {"--law", "plain", "--every", "100"}));
  const auto shortWay = simulateJson(with(kUnwinding, {"--law", "sign-eta", "--every", "100"}));
  EXPECT_GT(plain.at("summary").at("angle_turned_deg").get<double>(), 340.0);
  EXPECT_LT(shortWay.at("summary").at("angle_turned_deg").get<double>(), 15.0);
  for (const auto* j : {&plain, &shortWay}) {
    const auto& summary = j->at("summary");
    EXPECT_LT(summary.at("final_error_deg").get<double>(), 0.1);
    EXPECT_LE(summary.at("max_V_increase").get<double>(), 1e-12);
    EXPECT_EQ(j->at("samples").size(), 41u);  // steps 0, 100, ..., 4000
    // The summary's angle is the last sample's.
    EXPECT_EQ(summary.at("angle_turned_deg"), j->at("samples").back().at("angle_turned_deg"));
  }
  // The same numbers as the library.
  AttitudeController c;
  c.Kd = 2.0 * Eigen::Matrix3d::Identity();
  AttitudeState start;
  start.q = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitZ(), deg2rad(350));
  const SimulationResult lib = simulateAttitude(lessonBody(), c, start, 0.01, 40);
  expectClose(plain.at("summary").at("angle_turned_deg").get<double>(), rad2deg(lib.angleTurned),
              "angle turned");
  expectClose(plain.at("summary").at("final_error_deg").get<double>(),
              rad2deg(lib.samples.back().qe.toAxisAngle().angle), "final error");
}

TEST(SimulateControl, VIsNonIncreasingAndItsRateIsTheDampingTerm) {
  const auto j =
      simulateJson(with(kUnwinding, {"--law", "plain", "--start-rates", "0.5", "-0.3", "0.2",
                                     "--desired", "quaternion", "0.1", "0.2", "0.3", "0.927"}));
  const auto& samples = j.at("samples");
  for (std::size_t n = 1; n < samples.size(); ++n) {
    ASSERT_LE(samples[n].at("V").get<double>(), samples[n - 1].at("V").get<double>() + 1e-12) << n;
    // V̇ = −ωᵀK_dω with K_d = 2·1.
    const std::vector<double> w = numbers(samples[n].at("omega"));
    expectClose(samples[n].at("V_dot").get<double>(),
                -2 * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), "V_dot");
  }
}

TEST(SimulateControl, DesiredKindsAreTheLibrarysRotations) {
  const EulerParams start = EulerParams::fromAxisAngle(Eigen::Vector3d::UnitZ(), deg2rad(350));
  const struct {
    std::vector<std::string> desired;
    EulerParams expected;
  } cases[] = {
      {{"axis-angle", "0", "2", "0", "30"},
       EulerParams::fromAxisAngle(Eigen::Vector3d::UnitY(), deg2rad(30))},
      // Within 0.01 of unit length: normalised.
      {{"quaternion", "0", "0", "0.2588190", "0.9659258"},
       EulerParams::fromVector(Eigen::Vector4d(0, 0, 0.2588190, 0.9659258).normalized())},
      {{"euler:zyx", "10", "20", "30"},
       fromEuler(*EulerSequence::parse("zyx"), Eigen::Vector3d(10, 20, 30) * deg2rad(1.0))},
  };
  for (const auto& c : cases) {
    const auto j = simulateJson(
        with(with(kUnwinding, {"--law", "plain", "--every", "4000", "--desired"}), c.desired));
    const std::vector<double> qe = numbers(j.at("samples")[0].at("q_e"));
    const Eigen::Vector4d expected = errorQuaternion(start, c.expected).toVector();
    for (int k = 0; k < 4; ++k) expectClose(qe[k], expected[k], c.desired[0]);
  }
}

// --- simulate interpolate ---------------------------------------------------------------------

const std::vector<std::string> kInterpolateColumns = split(
    "s,q_euler_1,q_euler_2,q_euler_3,q_euler_4,q_slerp_1,q_slerp_2,q_slerp_3,q_slerp_4,"
    "q_nlerp_1,q_nlerp_2,q_nlerp_3,q_nlerp_4,omega_euler_deg,to_go_euler_deg,length_euler_deg,"
    "omega_slerp_deg,to_go_slerp_deg,length_slerp_deg,omega_nlerp_deg,to_go_nlerp_deg,"
    "length_nlerp_deg");

const char* const kNearLock = "interpolate --from euler:ZYX 0 85 0 --to euler:ZYX 170 85 -170 ";

TEST(SimulateInterpolate, CsvMatchesTheLibrary) {
  const Csv csv = simulateCsv(
      words("interpolate --from euler:zxz 10 40 -30 --to euler:zxz 100 20 60 --samples 11"));
  EXPECT_EQ(csv.columns, kInterpolateColumns);
  ASSERT_EQ(csv.rows.size(), 11u);
  const InterpolationEnds ends{*EulerSequence::parse("zxz"),
                               Eigen::Vector3d(10, 40, -30) * deg2rad(1.0),
                               Eigen::Vector3d(100, 20, 60) * deg2rad(1.0), true};
  const EulerParams b = fromEuler(ends.sequence, ends.to);
  const struct {
    const char* name;
    Interpolation method;
  } methods[] = {{"euler", Interpolation::EulerLinear},
                 {"slerp", Interpolation::Slerp},
                 {"nlerp", Interpolation::Nlerp}};
  for (std::size_t n = 0; n < csv.rows.size(); ++n) {
    const double s = n / 10.0;
    const std::string at = "row " + std::to_string(n);
    expectClose(csv.number(n, "s"), s, at);
    for (const auto& m : methods) {
      const std::string name = m.name;
      const EulerParams q = interpolate(m.method, ends, s);
      for (int i = 0; i < 4; ++i) {
        expectClose(csv.number(n, "q_" + name + "_" + std::to_string(i + 1)), q.toVector()[i], at);
      }
      expectClose(csv.number(n, "omega_" + name + "_deg"), rad2deg(angularSpeed(m.method, ends, s)),
                  at);
      expectClose(csv.number(n, "to_go_" + name + "_deg"), rad2deg(angleBetween(q, b)), at);
      // The length so far, against the library's own integral from 0.
      EXPECT_NEAR(csv.number(n, "length_" + name + "_deg"),
                  rad2deg(pathLength(m.method, ends, 0.0, s)), 1e-9)
          << at;
    }
  }
}

TEST(SimulateInterpolate, NearLockTheEulerPathIsFarLongerAndSlerpsIsTheShortestTurn) {
  const auto j = simulateJson(words(std::string(kNearLock) + "--samples 201"));
  const auto& summary = j.at("summary");
  const double shortest = summary.at("shortest_deg").get<double>();
  EXPECT_LT(shortest, 25.0);
  EXPECT_TRUE(summary.at("flipped").get<bool>());
  const auto& length = summary.at("length_deg");
  EXPECT_NEAR(length.at("slerp").get<double>(), shortest, 1e-9);
  EXPECT_NEAR(length.at("nlerp").get<double>(), shortest, 1e-6);
  EXPECT_GT(length.at("euler").get<double>(), 10 * shortest);
  // Slerp's |ω| per unit of s is its whole turn, at every sample.
  for (const auto& x : j.at("samples")) {
    EXPECT_NEAR(x.at("omega_slerp_deg").get<double>(), shortest, 1e-9);
  }
  EXPECT_EQ(length.at("euler"), j.at("samples").back().at("length_euler_deg"));
}

TEST(SimulateInterpolate, TheLongWayIsThreeSixtyMinusTheShortTurn) {
  const std::string pair =
      "interpolate --from euler:ZYX 170 0 0 --to euler:ZYX -170 0 0 --samples 5 ";
  const auto shortWay = simulateJson(words(pair));
  const auto longWay = simulateJson(words(pair + "--long-way"));
  EXPECT_NEAR(shortWay.at("summary").at("length_deg").at("slerp").get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(longWay.at("summary").at("length_deg").at("slerp").get<double>(), 340.0, 1e-9);
  EXPECT_FALSE(longWay.at("summary").at("flipped").get<bool>());
}

// --- simulate platform ------------------------------------------------------------------------

const std::vector<std::string> kPlatformColumns = split(
    "t,q_1,q_2,q_3,q_4,omega_1,omega_2,omega_3,three_a,three_b,three_c,three_rate_a,"
    "three_rate_b,three_rate_c,four_1,four_2,four_3,four_4,four_rate_1,four_rate_2,four_rate_3,"
    "four_rate_4,middle_deg,lamp_70,coarse_align_85,lock");

TEST(SimulatePlatform, CsvMatchesTheLibrary) {
  const Csv csv = simulateCsv(
      words("platform --path barrel-roll --servo-limit 20 --duration 6 --step 0.02 --every 30"));
  EXPECT_EQ(csv.columns, kPlatformColumns);
  ASSERT_EQ(csv.rows.size(), 11u);
  PlatformSettings settings = vehiclePaths()[1].settings;
  settings.servoLimit = deg2rad(20.0);
  settings.step = 0.02;
  PlatformSimulation lib(settings);
  for (std::size_t n = 0; n < csv.rows.size(); ++n) {
    while (lib.stepIndex() < static_cast<long>(30 * n)) lib.step();
    const PlatformSample& s = lib.sample();
    const std::string at = "row " + std::to_string(n);
    expectClose(csv.number(n, "t"), s.t, at);
    for (int i = 0; i < 4; ++i) {
      const std::string k = std::to_string(i + 1);
      expectClose(csv.number(n, "q_" + k), s.q.toVector()[i], at);
      expectClose(csv.number(n, "four_" + k), rad2deg(s.four[i]), at);
      expectClose(csv.number(n, "four_rate_" + k), rad2deg((*s.fourRates)[i]), at);
    }
    for (int i = 0; i < 3; ++i) {
      const std::string k(1, "abc"[i]);
      expectClose(csv.number(n, "three_" + k), rad2deg(s.three[i]), at);
      expectClose(csv.number(n, "three_rate_" + k), rad2deg((*s.threeRates)[i]), at);
    }
    expectClose(csv.number(n, "middle_deg"), rad2deg(s.middle), at);
    EXPECT_EQ(csv.cell(n, "lamp_70"), rad2deg(s.middle) > 70.0 ? "1" : "0") << at;
  }
}

TEST(SimulatePlatform, APurePitchLocksTheThreeGimbalsAtNineSeconds) {
  const auto j = simulateJson(
      words("platform --path rates --omega 0 -10 0 --duration 10 --step 0.01 --every 100"));
  const auto& samples = j.at("samples");
  ASSERT_EQ(samples.size(), 11u);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& x = samples[i];
    EXPECT_EQ(x.at("lamp_70").get<bool>(), i >= 8) << i;  // 80°, 90°, then back to 80°
    EXPECT_EQ(x.at("lock").get<bool>(), i == 9) << i;
    EXPECT_EQ(x.at("three_rate").is_null(), i == 9) << i;
    EXPECT_FALSE(x.at("four_rate").is_null()) << i;
  }
  EXPECT_NEAR(samples[9].at("middle_deg").get<double>(), 90.0, 1e-9);
}

TEST(SimulatePlatform, OnThePitchOverTheThreeGimbalsRaceAndTheFourStayWithinTheLimit) {
  const auto j = simulateJson(words("platform --path pitch-over --duration 18 --step 0.01"));
  double three = 0.0, four = 0.0, innerRoll = 0.0;
  for (const auto& x : j.at("samples")) {
    for (double r : numbers(x.at("three_rate"))) three = std::max(three, std::abs(r));
    for (double r : numbers(x.at("four_rate"))) four = std::max(four, std::abs(r));
    innerRoll = std::max(innerRoll, std::abs(numbers(x.at("four"))[2]));
  }
  EXPECT_GT(three, 300.0);
  EXPECT_LT(four, 61.0);  // the outer roll's limit, 60°/s by default
  EXPECT_LT(innerRoll, 6.0);
}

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
        BadInput{"TooManySteps", words(kRates + "--step 1e-6 --duration 10.5"), "at most 10000000"},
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
                 "at most 10000000"},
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
