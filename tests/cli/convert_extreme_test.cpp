// `gimbal-lab convert` at extreme magnitudes: huge and tiny quaternions, axes and matrices give
// their rotations, subnormals are numbers, huge degrees are reduced exactly.
#include <gtest/gtest.h>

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

// Issue 13, item 5: extreme magnitudes are the rotation they scale.
TEST(ConvertExtremeMagnitudes, HugeQuaternionIsItsDirection) {
  const auto j = convertJson(
      {"--from", "quaternion", "--to", "quaternion", "--normalize", "1e200", "0", "0", "0"});
  EXPECT_EQ(quaternionOf(j), Eigen::Vector4d(1, 0, 0, 0));
}

TEST(ConvertExtremeMagnitudes, HugeAxisIsItsDirection) {
  // 90° about x: ε = (sin 45°, 0, 0, cos 45°).
  const Eigen::Vector4d q = quaternionOf(
      convertJson({"--from", "axis-angle", "--to", "quaternion", "1e200", "0", "0", "90"}));
  EXPECT_LT((q - Eigen::Vector4d(std::sqrt(0.5), 0, 0, std::sqrt(0.5))).norm(), 1e-15);
}

TEST(ConvertExtremeMagnitudes, TinyAxisGivesAnOrthonormalMatrix) {
  const Eigen::Matrix3d m = matrixOf(
      convertJson({"--from", "axis-angle", "--to", "matrix", "1e-160", "1e-160", "0", "90"}));
  EXPECT_LT(orthonormalityError(m), 1e-15);
  const Eigen::Matrix3d peer =
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  EXPECT_LT(maxAbsDiff(m, peer), 1e-15);
}

TEST(ConvertExtremeMagnitudes, TinyQuaternionNormalisesToUnitLength) {
  const Eigen::Vector4d q = quaternionOf(convertJson(
      {"--from", "quaternion", "--to", "quaternion", "--normalize", "1e-160", "1e-160", "0", "0"}));
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_LT((q - Eigen::Vector4d(std::sqrt(0.5), std::sqrt(0.5), 0, 0)).norm(), 1e-15);
}

TEST(ConvertExtremeMagnitudes, TinyAndSubnormalNumbersAreNotZero) {
  const Eigen::Vector4d halfTurnAboutX(1, 0, 0, 0);
  for (const char* tiny : {"1e-300", "1e-310"}) {
    EXPECT_EQ(quaternionOf(convertJson({"--from", "quaternion", "--to", "quaternion", "--normalize",
                                        tiny, "0", "0", "0"})),
              halfTurnAboutX)
        << tiny;
    const Eigen::Vector4d q = quaternionOf(
        convertJson({"--from", "axis-angle", "--to", "quaternion", tiny, "0", "0", "90"}));
    EXPECT_LT((q - Eigen::Vector4d(std::sqrt(0.5), 0, 0, std::sqrt(0.5))).norm(), 1e-15) << tiny;
  }
  // 1e-400 underflows to 0: the axis (1e-400, 1, 0) is the y axis.
  const Eigen::Vector4d q = quaternionOf(
      convertJson({"--from", "axis-angle", "--to", "quaternion", "1e-400", "1", "0", "90"}));
  EXPECT_LT((q - Eigen::Vector4d(0, std::sqrt(0.5), 0, std::sqrt(0.5))).norm(), 1e-15);
}

TEST(ConvertExtremeMagnitudes, ScaledMatrixIsOrthonormalisedToItsRotation) {
  const Eigen::Matrix3d R = axisRotation(2, deg2rad(30));
  std::vector<std::string> args = {"--from", "matrix", "--to", "quaternion", "--orthonormalize"};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) args.push_back(exact(1e-160 * R(r, c)));
  }
  const Eigen::Vector4d q = quaternionOf(convertJson(args));
  EXPECT_LT((q - Eigen::Vector4d(0, 0, std::sin(deg2rad(15)), std::cos(deg2rad(15)))).norm(),
            1e-15);
}

TEST(ConvertExtremeMagnitudes, DegreesAreReducedExactly) {
  // 2^100 = 16 (mod 360): 2^100 ≡ 0 (mod 8) and 2^12 ≡ 1 (mod 45), so 2^100 ≡ 2^4 (mod 45).
  const auto j = convertJson({"--from", "axis-angle", "--to", "axis-angle", "0", "0", "1",
                              "1267650600228229401496703205376"});
  EXPECT_NEAR(j.at("axis_angle").at("angle").get<double>(), 16.0, 1e-12);
  EXPECT_NEAR(j.at("axis_angle").at("axis")[2].get<double>(), 1.0, 1e-15);
}

// The property of the issue, through the process: 10^k times the input is the same rotation.
TEST(ConvertExtremeMagnitudes, ScaledInputsGiveTheUnscaledResult) {
  std::mt19937_64 rng(2013);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k : {-300, -200, -160, -100, 100, 160, 200, 300}) {
    const double scale = std::pow(10.0, k);
    const Eigen::Vector4d v(n(rng), n(rng), n(rng), n(rng));
    const auto quaternionFrom = [&](const std::string& from, const Eigen::Vector4d& in) {
      std::vector<std::string> args = {"--from", from, "--to", "quaternion", "--normalize"};
      for (int i = 0; i < 4; ++i) args.push_back(exact(in[i]));
      return quaternionOf(convertJson(args));
    };
    EXPECT_LE((quaternionFrom("quaternion", scale * v) - quaternionFrom("quaternion", v))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-15)
        << k;
    const Eigen::Vector4d axisAngle(v[0], v[1], v[2], 75.0);
    const Eigen::Vector4d scaledAxis(scale * v[0], scale * v[1], scale * v[2], 75.0);
    EXPECT_LE((quaternionFrom("axis-angle", scaledAxis) - quaternionFrom("axis-angle", axisAngle))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-15)
        << k;
  }
}

}  // namespace
}  // namespace gimbal
