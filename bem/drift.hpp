// Mean (second-order, time-averaged) horizontal wave drift force from the far field: the momentum
// the body removes from the incident wave and sends away in its scattered and radiated waves
// (Maruo 1960; Newman 1967), from the Kochin functions of the body-surface solution.
#pragma once

#include "bem/results.hpp"
#include "mesher/panel_mesh.hpp"

#include <vector>

namespace tethys::bem {

/// Mean drift per unit incident amplitude squared, for each heading: surge and sway force [N/m²],
/// yaw moment about the reference point [N m/m²].
struct MeanDrift {
  std::vector<double> surge, sway, yaw;
};

/// Far-field mean drift (Maruo's formula). With the outgoing elevation η_d ~ a(θ) e^{−ikR}/√R,
///   F̄_x = (1/c) ∫_0^{2π} P(θ) (cos β − cos θ) dθ,  P(θ) = ½ ρ g c_g |a(θ)|²
/// (the wave momentum flux is the energy flux over the phase speed c; the extinguished incident
/// momentum equals the total outgoing power by energy conservation, so the formula holds for a
/// fixed body, and for a freely floating body without external damping). Likewise F̄_y with sin.
/// Yaw (Newman 1967, from the angular-momentum flux through a far vertical cylinder, on which the
/// pressure has no moment), about the origin:
///   M̄_z = −½ρ (g/k²)(c_g/c) [ −k ∫ Im{a'(θ) a*(θ)} dθ + 2 √(2πk) Re{e^{iπ/4} a'(β)} ],
/// then moved to the reference point (M̄_z − x_r F̄_y + y_r F̄_x); derivation in docs/theory.md §10.
/// `motions`: the body's complex motion amplitudes per heading (RAOs about the solver's reference
/// point, rotations in rad/m) — empty for the body held fixed. Finite depth uses the propagating
/// mode's far field, deep water e^{kz}.
[[nodiscard]] MeanDrift far_field_mean_drift(const PanelMesh& hull, const FrequencyResult& result, const Environment& env,
                                            const std::vector<double>& heading_deg, const Vec3& reference_point,
                                            const std::vector<Vec6c>& motions = {}, int n_theta = 256);

}  // namespace tethys::bem
