// Kochin functions (far-field amplitudes) of the radiation problems, and the radiation damping
// they imply through the radiated energy flux — an independent check of B from pressures.
#pragma once

#include "bem/results.hpp"
#include "mesher/panel_mesh.hpp"

#include <complex>
#include <vector>

namespace tethys::bem {

/// Deep-water Kochin function of a body-surface potential φ with normal velocity ∂φ/∂n = σ:
///   H(θ) = ∫_S [φ ∂E/∂n − σ E] dS,  E = e^{Kζ + iK(ξ cos θ + η sin θ)},
/// so that φ ~ −(iK/2) √(2/(πKR)) e^{−i(KR − π/4)} e^{Kz} H(θ) far away (e^{iωt}; Newman 1977 §6.17).
/// `potential` and `normal_velocity` are per panel (centroid values), K = ω²/g [1/m].
[[nodiscard]] std::vector<std::complex<double>> kochin_function(const PanelMesh& mesh,
                                                               const Eigen::VectorXcd& potential,
                                                               const Eigen::VectorXcd& normal_velocity, double K,
                                                               const std::vector<double>& theta_rad);

/// Radiation damping from the energy radiated to infinity, deep water:
///   B_ij = (ρ ω K / 4π) Re ∫_0^{2π} H_i(θ) H_j*(θ) dθ,
/// with H_j the Kochin function of radiation mode j (unit velocity; rotations about
/// `reference_point`). `n_theta` equally spaced directions (trapezoidal rule, spectrally accurate).
[[nodiscard]] Mat6 far_field_radiation_damping(const PanelMesh& mesh, const FrequencyResult& result, double rho,
                                               double g, const Vec3& reference_point, int n_theta = 128);

}  // namespace tethys::bem
