// Directional spreading of a short-crested sea: the cos^2s distribution about the mean heading,
// discretised into headings with weights that sum to 1 (docs/motion_theory.md §13).
#pragma once

#include <vector>

namespace tethys::motion {

/// D(θ) = K(s) cos^2s(θ − θ0) for |θ − θ0| < 90°, 0 beyond, K = Γ(s + 1)/(√π Γ(s + ½)) so that
/// ∫ D dθ = 1 over θ in radians (DNV-RP-C205 §3.5.8.4 with n = 2s; OrcaFlex's "cos^2s" spreading).
/// `delta_rad` = θ − θ0 [rad], s ≥ 0; returns [1/rad].
[[nodiscard]] double cos2s_spreading(double delta_rad, double s);

/// One heading of a discretised spread sea: the energy of the sea arriving from it is `weight`
/// times the spectrum.
struct SpreadHeading {
  double heading_deg{0};  ///< direction of propagation [deg]
  double weight{0};       ///< fraction of the energy [-]; the weights of a set sum to 1
};

/// `count` headings at the centres of equal bins over θ0 ± 90°, each weighted by ∫ D over its bin
/// (Simpson's rule), then divided by the sum so that the weights add to 1 to round-off. count = 1
/// or s = inf: the long-crested sea {θ0, 1}. Throws std::invalid_argument for count < 1 or s < 0.
[[nodiscard]] std::vector<SpreadHeading> spread_headings(double mean_heading_deg, double s, int count);

}  // namespace tethys::motion
