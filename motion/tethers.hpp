// Tethers as straight, weightless, elastic lines with exact end coordinates (SEAFLOATER's model,
// seed 000): tensions at any body pose and the exact 6×6 tangent stiffness there, axial (EA/L0)
// plus geometric (T/l, the inverted pendulum), valid for inclined and non-parallel tethers.
// docs/motion_theory.md §3.
#pragma once

#include "motion/rigid_body.hpp"

#include <vector>

namespace tethys::motion {

/// A tether at one body pose.
struct TetherState {
  Vec3 top{Vec3::Zero()};        ///< top position [m]
  Vec3 direction{Vec3::UnitZ()}; ///< unit vector from the anchor to the top
  double length{0};              ///< stretched length l [m]
  double unstretched_length{0};  ///< L0 [m]
  double tension{0};             ///< effective top tension T [N] (0 when slack)
  double axial_stiffness{0};     ///< dT/dl = EA/L0 [N/m] (0 when slack)
  bool slack{false};
};

/// L0 of a tether: its unstretched_length if > 0, else from the pretension at the mean position,
/// L0 = l_mean / (1 + T/EA). Throws InputError naming the tether for EA ≤ 0, a zero-length tether,
/// or a negative pretension.
[[nodiscard]] double unstretched_length(const Tether& tether);

/// State of one tether with the body at `pose` (reference point `ref` [m]).
[[nodiscard]] TetherState tether_state(const Tether& tether, const Pose& pose, const Vec3& ref);
[[nodiscard]] std::vector<TetherState> tether_states(const std::vector<Tether>& tethers, const Pose& pose,
                                                     const Vec3& ref);

/// Sum of the tether forces on the body at `pose`, as (force [N], moment about the displaced
/// reference point [N m]).
[[nodiscard]] Vec6 tether_force(const std::vector<Tether>& tethers, const Pose& pose, const Vec3& ref);

/// Exact tangent stiffness −∂Q/∂ξ [SI] of the tether forces at `pose`, for increments ξ = (δt, δθ)
/// about the displaced reference point (Pose::incremented): per tether the point-force stiffness with
/// spring S = (EA/L0) e eᵀ + (T/l)(I − e eᵀ) and force f = −T e (rigid_body.hpp).
[[nodiscard]] Mat6 tether_stiffness(const std::vector<Tether>& tethers, const Pose& pose, const Vec3& ref);

/// The same by central differences of tether_force with step h (translation [m] and rotation [rad]):
/// the check of tether_stiffness.
[[nodiscard]] Mat6 tether_stiffness_finite_difference(const std::vector<Tether>& tethers, const Pose& pose,
                                                      const Vec3& ref, double step = 1e-5);

/// Linearised axial tension change per unit body displacement: δT = (EA/L0) e · (ξ_t + ξ_θ × r), a row
/// of 6 [N/m, N/rad], r = top − displaced reference point.
[[nodiscard]] Eigen::Matrix<double, 1, 6> tension_sensitivity(const TetherState& state, const Pose& pose,
                                                              const Vec3& ref);

/// Mass matrix [SI] of one third of each tether's mass lumped at its top (Oran 1983): structural
/// mass m L/3 along the tether, (m + Ca ρ π D²/4) L/3 across it (lateral motion carries the added
/// mass, Oran eq. 18), at the tops of `states`.
[[nodiscard]] Mat6 lumped_tether_mass(const std::vector<Tether>& tethers, const std::vector<TetherState>& states,
                                      const Pose& pose, const Vec3& ref, double rho);

}  // namespace tethys::motion
