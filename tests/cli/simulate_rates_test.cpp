// `gimbal-lab simulate rates` as a real process: its CSV and JSON against the core library
// called here directly, through the lock, in radians, every Nth step.
#include <gtest/gtest.h>

#include "core/rate_comparison.hpp"
#include "simulate_support.hpp"

namespace gimbal {
namespace {

using namespace test;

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
    "rate_a,rate_b,rate_c,beta,err_rk4_deg,err_euler_deg,axis_int_1,axis_int_2,axis_int_3,"
    "angle_int,err_axis_angle_deg,lock,euler_failed,axis_angle_failed");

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
    for (int i = 0; i < 3; ++i) {
      expectClose(csv.number(n, "axis_int_" + std::to_string(i + 1)), s.axisIntegrated[i], at);
    }
    expectClose(csv.number(n, "angle_int"), rad2deg(s.angleIntegrated), at);
    expectClose(csv.number(n, "err_axis_angle_deg"), s.errAxisAngleDeg, at);
    EXPECT_EQ(csv.cell(n, "lock"), "0");
    EXPECT_EQ(csv.cell(n, "euler_failed"), "0");
    EXPECT_EQ(csv.cell(n, "axis_angle_failed"), "0");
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

}  // namespace
}  // namespace gimbal
