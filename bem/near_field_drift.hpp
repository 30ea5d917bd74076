// Mean (time-averaged second-order) wave drift force and moment by direct integration of the
// pressure over the mean wetted surface and the waterline (Pinkster 1980; Ogilvie 1983), all six
// components, for the body held fixed or moving with given first-order motions.
#pragma once

#include "bem/results.hpp"
#include "bem/surface_velocity.hpp"
#include "mesher/panel_mesh.hpp"

#include <vector>

namespace tethys::bem {

/// Near-field mean drift per unit wave amplitude squared [N/m², N m/m²], about `reference_point`,
/// per heading (docs/theory.md §11 for the terms and their limits):
///   F̄ = −¼ρg ∮ |ζ_r|² n/|n_h| dl + ¼ρ ∫∫ |∇φ|² n dS + ½ρ ∫∫ Re{X·(iω∇φ)*} n dS
///       + ρg ∫∫ X̄₃⁽²⁾ n dS + ½ Re{α × F₁*} + R̄⁽²⁾ F₀,
/// moments likewise with (x − x_r) × n and ½ Re{ξ × F₁* + α × M₁*} + ½ Re{ξ × (α* × F₀)} + R̄⁽²⁾ M₀.
/// `hull`: the hull panels the result's potentials are on (no lid panels); `gradient` built on it.
/// `motions`: ξ (translations, rotations α) per heading about `reference_point` per unit wave
/// amplitude — empty for the body held fixed. The result is the pressure force on the wetted
/// surface; the body's weight (whose second-order moment is X⁽²⁾(x_G) × (−mg e_z)) is not in it.
[[nodiscard]] std::vector<Vec6> near_field_mean_drift(const PanelMesh& hull, const SurfaceGradient& gradient,
                                                      const FrequencyResult& result, const Environment& env,
                                                      const std::vector<double>& heading_deg,
                                                      const Vec3& reference_point,
                                                      const std::vector<Vec6c>& motions = {});

}  // namespace tethys::bem
