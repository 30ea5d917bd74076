// Motions of a freely floating rigid body in regular waves from one frequency's BEM result: the
// 6×6 equations of motion solved per heading. The one 6×6 frequency-domain solve that the BEM
// stage (drift, field points of the floating body) and the motion stage can both call.
#pragma once

#include "bem/results.hpp"

#include <vector>

namespace tethys::bem {

/// Solves [−ω² (M + A(ω)) + iω (B(ω) + B_extra) + C] ξ = X(ω, β) for every heading of `result`
/// (e^{iωt}; WAMIT Theory Manual eq. 4.3, with its e^{iωt} sign of the damping term). M the body's
/// mass matrix and C its total stiffness (hydrostatic + gravity + any mooring) about the solver's
/// reference point [SI]; X the diffraction excitation. Returns ξ per unit wave amplitude
/// [m/m, rad/m], about the reference point. Throws std::runtime_error when the 6×6 matrix is
/// singular (an unrestrained mode with no mass, e.g. a zero inertia and zero stiffness).
[[nodiscard]] std::vector<Vec6c> free_floating_motions(const FrequencyResult& result, const Mat6& mass,
                                                       const Mat6& stiffness, const Mat6& extra_damping = Mat6::Zero());

/// The hydrostatic-equilibrium body a mesh alone implies: mass ρV at the centre of gravity `cog`
/// [m], radii of gyration `gyration` [m] about axes through the CoG parallel to x, y, z; its 6×6
/// mass matrix about `reference_point` (WAMIT User Manual eq. 3.9) and its weight's restoring
/// (C44 = C55 = −m g z_G, C46 = m g x_G, C56 = m g y_G with (x_G, y_G, z_G) = cog − reference_point,
/// WAMIT User Manual §3.1) to add to the buoyancy-only hydrostatic stiffness.
struct EquilibriumBody {
  double mass{0};                  ///< [kg]
  Mat6 mass_matrix{Mat6::Zero()};  ///< about the reference point [kg, kg m, kg m²]
  Mat6 gravity_stiffness{Mat6::Zero()};  ///< [N/m, N, N m]
};
[[nodiscard]] EquilibriumBody equilibrium_body(double displaced_volume, const Vec3& cog, const Vec3& gyration,
                                               const Vec3& reference_point, const Environment& environment);

}  // namespace tethys::bem
