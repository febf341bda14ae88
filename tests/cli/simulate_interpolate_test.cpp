// `gimbal-lab simulate interpolate` as a real process: its rows against the library, near
// lock, and the long way.
#include <gtest/gtest.h>

#include "core/interpolation.hpp"
#include "simulate_support.hpp"

namespace gimbal {
namespace {

using namespace test;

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
      expectClose(csv.number(n, "omega_" + name + "_deg"),
                  rad2deg(angularSpeed(m.method, ends, s).value()), at);
      expectClose(csv.number(n, "to_go_" + name + "_deg"), rad2deg(angleBetween(q, b)), at);
      // The length so far, against the library's own integral from 0.
      EXPECT_NEAR(csv.number(n, "length_" + name + "_deg"),
                  rad2deg(pathLength(m.method, ends, 0.0, s).value()), 1e-9)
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

}  // namespace
}  // namespace gimbal
