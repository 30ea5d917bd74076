// Morison elements cut into strips (Gauss points along the submerged part), undisturbed-wave
// kinematics at the strips, and the equivalent linearisation of quadratic drag |u| u in the plane
// normal to the member: regular wave (least squares over one cycle; 8/(3π) without current) and
// stochastic (Gaussian; Borgman's √(8/π) σ without current), both with current (Krolikowski & Gay
// 1980). docs/motion_theory.md §6.
#pragma once

#include "motion/rigid_body.hpp"

#include <vector>

namespace tethys::motion {

/// One Gauss point of a Morison element, at the body pose it was cut for.
struct MorisonStrip {
  int element{0};                 ///< index in MotionModel::morison
  Vec3 point{Vec3::Zero()};       ///< [m]
  Vec3 axis{Vec3::UnitZ()};       ///< unit axis of the member
  Eigen::Matrix<double, 3, 2> normal_basis;  ///< two orthonormal vectors normal to the axis
  double length{0};               ///< Gauss weight: length this point stands for [m]
  double drag_factor{0};          ///< ½ ρ Cd D × length [kg/m]: drag force = drag_factor |u| u
  double added_mass{0};           ///< ρ Ca π D²/4 × length [kg] (0 without inertia)
  double inertia_mass{0};         ///< ρ (1 + Ca) π D²/4 × length [kg] (0 without inertia)
};

/// Strips of every element at `pose`: the part of each element below z = 0 (at that pose), with
/// element.strips Gauss–Legendre points. Throws InputError naming the element for D ≤ 0, Cd < 0,
/// zero length or strips < 1.
[[nodiscard]] std::vector<MorisonStrip> morison_strips(const std::vector<MorisonElement>& elements,
                                                       const Pose& pose, const Vec3& ref, double rho);

/// Undisturbed wave velocity [m/s per m of wave amplitude] at x for frequency ω, heading [deg]
/// (Airy, e^{iωt}; bem/incident_wave.hpp). z > 0 is evaluated as z = 0 (no stretching).
[[nodiscard]] Vec3c wave_velocity(const Vec3& x, double omega, double heading_deg, const bem::Environment& env);

/// Wavenumber k with ω² = g k tanh(k h) [1/m].
[[nodiscard]] double wavenumber(double omega, const bem::Environment& env);

/// Equivalent linear drag in the normal plane: |u| u ≈ mean + gain · ũ for u = current + ũ.
struct DragLinearisation {
  Eigen::Matrix2d gain{Eigen::Matrix2d::Zero()};  ///< [m/s]
  Eigen::Vector2d mean{Eigen::Vector2d::Zero()};  ///< mean of |u| u [m²/s²]
};

/// Regular wave: ũ = Re{amplitude e^{iφ}} over one cycle; gain by least squares over the cycle
/// (E[f ũᵀ] E[ũ ũᵀ]⁻¹ on the orbit's principal axes; across a straight or nearly straight orbit
/// its limit, the gradient weighted by 2 sin² of the orbit phase). 1D, no current: gain =
/// 8|û|/(3π) along the orbit, 4|û|/(3π) across it (Krolikowski & Gay 1980; docs eq. 6.2).
[[nodiscard]] DragLinearisation linearise_drag_regular(const Eigen::Vector2d& current,
                                                      const Eigen::Vector2cd& amplitude);

/// Gaussian ũ with covariance `covariance`: gain = E[∂(|u|u)/∂u] (statistical linearisation,
/// identical to least squares for a Gaussian), mean = E[|u| u], by quadrature in polar coordinates
/// of the whitened velocity. 1D, no current: gain = √(8/π) σ (Borgman 1967).
[[nodiscard]] DragLinearisation linearise_drag_stochastic(const Eigen::Vector2d& current,
                                                         const Eigen::Matrix2d& covariance);

/// Closed forms in 1D (docs eq. 6.3–6.4), the checks of the two functions above:
/// stochastic: gain = 2[σ √(2/π) e^{−U²/2σ²} + U erf(U/(√2 σ))], mean = (U² + σ²) erf(U/(√2σ)) +
/// √(2/π) U σ e^{−U²/2σ²}; regular without current: 8 u0/(3π).
[[nodiscard]] double drag_gain_stochastic_1d(double current, double sigma);
[[nodiscard]] double drag_mean_stochastic_1d(double current, double sigma);

/// Current drag on the strips (current only, no waves): generalised force (force, moment about the
/// displaced reference point origin = ref + pose.translation) [N, N m].
[[nodiscard]] Vec6 current_drag_force(const std::vector<MorisonStrip>& strips, const CurrentProfile& current,
                                      const Vec3& origin);

}  // namespace tethys::motion
