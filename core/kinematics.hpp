// Rate kinematics (docs/math.md §4, eq. 9).
#pragma once

#include <Eigen/Core>

#include "core/euler.hpp"
#include "core/quaternion.hpp"

namespace gimbal {

// ε̇ = ½(−ω×ε + ηω), η̇ = −½ωᵀε, with ω in the body frame: q̇ = ½ q ⊗ (ω, 0).
// Returned as (ε̇1, ε̇2, ε̇3, η̇).
Eigen::Vector4d quaternionRate(const EulerParams& q, const Eigen::Vector3d& omegaBody);

struct EulerRates {
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();  // α̇, β̇, γ̇ in rad/s, when regular
  bool singular = false;  // at lock the rates do not exist; `rates` is then zero
  // β̇ alone exists at lock too: a2 is perpendicular to a1 and a3 always, so β̇ = a2ᵀ·Rω
  // (q cγ − r sγ for Z-Y-X); only α̇ and γ̇ separately are lost.
  double middle = 0.0;
};
// Euler-angle rates from body ω for any sequence: solves
// α̇ a1 + β̇ a2 + γ̇ a3 = R ω_body (§1, §4). For ZYX this is α̇ = (q sγ + r cγ)/cβ, ...
// Reports `singular` when |det[a1 a2 a3]| < tolerance instead of returning inf/NaN.
// `angles` and `rates` are in the order the sequence is written (extrinsic too).
EulerRates eulerRates(const EulerSequence& seq, const Eigen::Vector3d& angles,
                      const Eigen::Vector3d& omegaBody, double tolerance = 1e-12);

// Axis–angle rates (§4; the second lecture notes' reason for Euler parameters): for the turn
// φ about the unit axis a, with body ω, ȧ = ½[a× − cot(φ/2) a×a×]ω and φ̇ = aᵀω. Singular
// where sin(φ/2) = 0 (φ = 0, 2π, ...): there the axis is undefined and cot(φ/2) unbounded;
// `singular` within `tolerance` of it, the rates then zero.
struct AxisAngleRates {
  Eigen::Vector3d axisRate = Eigen::Vector3d::Zero();
  double angleRate = 0.0;
  bool singular = false;
};
AxisAngleRates axisAngleRates(const Eigen::Vector3d& axis, double angle,
                              const Eigen::Vector3d& omegaBody, double tolerance = 1e-12);

// The rate matrix (§4): body ω = E·(α̇, β̇, γ̇), rates in the order written, E = Rᵀ·[a1 a2 a3]
// with the axes' columns in the written order. det E = ±cos β (Tait–Bryan) or ±sin β
// (proper Euler); eulerRates applies E⁻¹, whose entries grow as 1/det E near lock.
Eigen::Matrix3d rateMatrix(const EulerSequence& seq, const Eigen::Vector3d& angles);

// Exact step for constant body ω over h: q ⊗ exp(ωh/2).
EulerParams integrateExact(const EulerParams& q, const Eigen::Vector3d& omegaBody, double h);
// Classic RK4 on eq. 9, then renormalised.
EulerParams integrateRK4(const EulerParams& q, const Eigen::Vector3d& omegaBody, double h);

// RK4 is stable for hλ on the negative real axis down to −2.785 and on the imaginary axis up
// to 2√2 ≈ 2.83. A step counts as stable when h·λ_max is at most this, a margin for what a
// linearisation leaves out (docs/math.md §4 and §5, "The step").
inline constexpr double kRk4StableProduct = 2.5;
// The longest stable step of integrateRK4 at body rate ω: eq. 9's rates are ±i|ω|/2, so
// h|ω|/2 ≤ kRk4StableProduct; infinite at rest.
double longestStableStep(const Eigen::Vector3d& omegaBody);

}  // namespace gimbal
