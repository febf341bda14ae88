// `gimbal-lab simulate platform` as a real process: its rows against the library, the pure
// pitch's lock, the pitch-over's race.
#include <gtest/gtest.h>

#include "core/platform.hpp"
#include "simulate_support.hpp"

namespace gimbal {
namespace {

using namespace test;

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

}  // namespace
}  // namespace gimbal
