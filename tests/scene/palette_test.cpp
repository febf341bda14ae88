// Colour-vision safe: the colours that tell the gimbal's rings, the axes, the interpolation
// paths, the rates lab's integrations and the platform's gimbals apart stay apart for the
// one boy in twelve with a red–green deficiency, and for tritanopes: pairwise CIEDE2000
// ≥ 10 after each of Machado, Oliveira and Fernandes (2009)'s full-severity simulations,
// applied to linear sRGB. The CIEDE2000 here is checked against Sharma, Wu and Dalal
// (2005)'s test pairs.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "core/euler.hpp"
#include "labs/interpolate/interpolate_scene.hpp"
#include "labs/platform/platform_scene.hpp"
#include "labs/rates/rates_colors.hpp"
#include "scene/models.hpp"

namespace gimbal {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kMinDifference = 10.0;

struct Deficiency {
  const char* name;
  Matrix3d simulate;  // on linear sRGB
};
const std::vector<Deficiency>& deficiencies() {
  static const std::vector<Deficiency> list = [] {
    Matrix3d protan, deutan, tritan;
    protan << 0.152286, 1.052583, -0.204868, 0.114503, 0.786281, 0.099216, -0.003882, -0.048116,
        1.051998;
    deutan << 0.367322, 0.860646, -0.227968, 0.280085, 0.672501, 0.047413, -0.011820, 0.042940,
        0.968881;
    tritan << 1.255528, -0.076749, -0.178779, -0.078411, 0.930809, 0.147602, 0.004733, 0.691367,
        0.303900;
    return std::vector<Deficiency>{{"normal vision", Matrix3d::Identity()},
                                   {"protanopia", protan},
                                   {"deuteranopia", deutan},
                                   {"tritanopia", tritan}};
  }();
  return list;
}

double linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// CIELAB (D65) of a linear sRGB colour.
Vector3d labOf(const Vector3d& rgb) {
  Matrix3d toXyz;
  toXyz << 0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505;
  const Vector3d xyz = toXyz * rgb;
  const Vector3d white(0.95047, 1.0, 1.08883);
  const auto f = [](double t) {
    constexpr double d = 6.0 / 29.0;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29.0;
  };
  const double fx = f(xyz.x() / white.x()), fy = f(xyz.y() / white.y()),
               fz = f(xyz.z() / white.z());
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double degrees(double radians) { return radians * 180.0 / kPi; }
double radians(double degrees) { return degrees * kPi / 180.0; }

// CIEDE2000 (Sharma, Wu and Dalal 2005, eqs. 1–19; kL = kC = kH = 1).
double ciede2000(const Vector3d& lab1, const Vector3d& lab2) {
  const double c1 = std::hypot(lab1[1], lab1[2]), c2 = std::hypot(lab2[1], lab2[2]);
  const double mean7 = std::pow((c1 + c2) / 2, 7);
  const double g = 0.5 * (1 - std::sqrt(mean7 / (mean7 + std::pow(25.0, 7))));
  const double a1 = (1 + g) * lab1[1], a2 = (1 + g) * lab2[1];
  const double cp1 = std::hypot(a1, lab1[2]), cp2 = std::hypot(a2, lab2[2]);
  const auto hue = [](double b, double a) {
    return a == 0 && b == 0 ? 0.0 : std::fmod(degrees(std::atan2(b, a)) + 360.0, 360.0);
  };
  const double h1 = hue(lab1[2], a1), h2 = hue(lab2[2], a2);
  double dh = 0.0;
  if (cp1 * cp2 != 0) {
    dh = h2 - h1;
    if (dh > 180) dh -= 360;
    if (dh < -180) dh += 360;
  }
  const double dL = lab2[0] - lab1[0], dC = cp2 - cp1;
  const double dH = 2 * std::sqrt(cp1 * cp2) * std::sin(radians(dh / 2));
  const double meanL = (lab1[0] + lab2[0]) / 2, meanC = (cp1 + cp2) / 2;
  double meanH = h1 + h2;
  if (cp1 * cp2 != 0) {
    if (std::abs(h1 - h2) <= 180) {
      meanH = (h1 + h2) / 2;
    } else {
      meanH = h1 + h2 < 360 ? (h1 + h2 + 360) / 2 : (h1 + h2 - 360) / 2;
    }
  }
  const double t = 1 - 0.17 * std::cos(radians(meanH - 30)) + 0.24 * std::cos(radians(2 * meanH)) +
                   0.32 * std::cos(radians(3 * meanH + 6)) -
                   0.20 * std::cos(radians(4 * meanH - 63));
  const double dTheta = 30 * std::exp(-std::pow((meanH - 275) / 25, 2));
  const double meanC7 = std::pow(meanC, 7);
  const double rc = 2 * std::sqrt(meanC7 / (meanC7 + std::pow(25.0, 7)));
  const double sl = 1 + 0.015 * std::pow(meanL - 50, 2) / std::sqrt(20 + std::pow(meanL - 50, 2));
  const double sc = 1 + 0.045 * meanC, sh = 1 + 0.015 * meanC * t;
  const double rt = -std::sin(radians(2 * dTheta)) * rc;
  return std::sqrt(std::pow(dL / sl, 2) + std::pow(dC / sc, 2) + std::pow(dH / sh, 2) +
                   rt * (dC / sc) * (dH / sh));
}

TEST(Palette, Ciede2000MatchesSharmasTestPairs) {
  // Pairs 1, 7, 17 and 25 of the paper's Table 1.
  EXPECT_NEAR(ciede2000({50, 2.6772, -79.7751}, {50, 0, -82.7485}), 2.0425, 1e-4);
  EXPECT_NEAR(ciede2000({50, 0, 0}, {50, -1, 2}), 2.3669, 1e-4);
  EXPECT_NEAR(ciede2000({50, 2.5, 0}, {73, 25, -18}), 27.1492, 1e-4);
  EXPECT_NEAR(ciede2000({60.2574, -34.0099, 36.2677}, {60.4626, -34.1751, 39.4387}), 1.2644, 1e-4);
}

// Every pair of `colors` (sRGB, 0..1) at least kMinDifference apart under each deficiency.
void expectApart(const std::string& what, const std::vector<Eigen::Vector3f>& colors) {
  for (const Deficiency& d : deficiencies()) {
    std::vector<Vector3d> labs;
    for (const Eigen::Vector3f& c : colors) {
      const Vector3d rgb(linear(c.x()), linear(c.y()), linear(c.z()));
      labs.push_back(labOf((d.simulate * rgb).cwiseMax(0.0).cwiseMin(1.0)));
    }
    for (std::size_t i = 0; i < labs.size(); ++i) {
      for (std::size_t j = i + 1; j < labs.size(); ++j) {
        EXPECT_GE(ciede2000(labs[i], labs[j]), kMinDifference)
            << what << ", " << d.name << ": colours " << i << " and " << j;
      }
    }
  }
}

TEST(Palette, TheAxesAndEveryGimbalsRingsStayApartUnderColourVisionDeficiencies) {
  expectApart("the x, y and z axes",
              {scene::axisColor(0), scene::axisColor(1), scene::axisColor(2)});
  for (const std::string& name : EulerSequence::allNames()) {
    const EulerSequence seq = *EulerSequence::parse(name);
    // The rings nest outer to inner in the intrinsic order (the inner one lighter).
    const auto& a = seq.axes;
    const bool intrinsic = seq.intrinsic;
    const int outer = intrinsic ? a[0] : a[2], inner = intrinsic ? a[2] : a[0];
    expectApart("the rings of " + name, {scene::ringColor(0, outer), scene::ringColor(1, a[1]),
                                         scene::ringColor(2, inner)});
  }
}

TEST(Palette, ThePathsTheIntegrationsAndThePlatformsGimbalsStayApart) {
  using labs::interpolate::methodColor;
  expectApart("the interpolation paths",
              {methodColor(Interpolation::EulerLinear), methodColor(Interpolation::Slerp),
               methodColor(Interpolation::Nlerp)});
  const auto rgb = [](const Eigen::Vector4f& c) { return Eigen::Vector3f(c.head<3>()); };
  expectApart("the rates lab's integrations",
              {rgb(labs::rates::kRk4Color), rgb(labs::rates::kEulerColor),
               rgb(labs::rates::kAxisAngleColor)});
  using labs::platform::GimbalRole;
  using labs::platform::roleColor;
  expectApart("the platform's gimbals",
              {roleColor(GimbalRole::OuterRoll), roleColor(GimbalRole::Pitch),
               roleColor(GimbalRole::InnerRoll), roleColor(GimbalRole::Azimuth)});
}

}  // namespace
}  // namespace gimbal
