// The mean drift of one frequency, both ways (far field: momentum; near field: pressure), for the
// body held fixed and, when its motions are given, freely floating: fills FrequencyResult's
// drift_momentum and drift_pressure (the contract with the writers and the slow-drift stage).
#pragma once

#include "bem/results.hpp"
#include "bem/surface_velocity.hpp"
#include "mesher/panel_mesh.hpp"

#include <vector>

namespace tethys::bem {

/// The hull panels of `mesh` (lid panels dropped), in the solver's order: the panels the
/// FrequencyResult potentials are on.
[[nodiscard]] PanelMesh hull_panels(const PanelMesh& mesh);

/// Fills result.drift_momentum (surge, sway, yaw; the other components zero) and
/// result.drift_pressure (all six) per heading, `fixed` always, `floating` when `floating_motions`
/// (one per heading, about `reference_point`, per unit wave amplitude) is not empty. Units:
/// N/m², N m/m² per unit wave amplitude squared, about `reference_point`.
void add_mean_drift(FrequencyResult& result, const PanelMesh& hull, const SurfaceGradient& gradient,
                    const Environment& environment, const std::vector<double>& heading_deg,
                    const Vec3& reference_point, const std::vector<Vec6c>& floating_motions = {});

}  // namespace tethys::bem
