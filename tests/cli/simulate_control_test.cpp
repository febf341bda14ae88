// `gimbal-lab simulate control` as a real process: its CSV and JSON against the core
// library, the unwinding lesson, V never rising, and every kind of attitude.
#include <gtest/gtest.h>

#include "core/attitude.hpp"
#include "simulate_support.hpp"

namespace gimbal {
namespace {

using namespace test;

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

}  // namespace
}  // namespace gimbal
