// Shared helpers for the core tests.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>

namespace gimbal::test {

inline double maxAbsDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// A uniformly distributed rotation: a normalised 4-D Gaussian sample.
inline Eigen::Quaterniond randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized();
}

}  // namespace gimbal::test
