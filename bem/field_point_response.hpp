// What a designer reads at field points for one frequency: the free-surface elevation (crest
// amplification), and the dynamic pressure and fluid velocity below the surface, for the body held
// fixed and moving with its motions (incident + diffracted + radiated fields).
#pragma once

#include "bem/results.hpp"
#include "bem/solver.hpp"

#include <array>
#include <vector>

namespace tethys::bem {

/// Per unit wave amplitude, e^{iωt}, points × headings. The `_floating` members are empty when no
/// motions were given.
struct FieldPointResponse {
  double omega{0};                    ///< [rad/s]
  std::vector<Vec3> points;           ///< [m], in the order given
  std::vector<bool> on_free_surface;  ///< z = 0 (to 1e-9 m): elevation; below: pressure, velocity
  Eigen::MatrixXcd elevation, elevation_floating;  ///< η = −(iω/g) φ at z = 0 [m/m] (zero below)
  Eigen::MatrixXcd pressure, pressure_floating;    ///< linear dynamic pressure p = −iωρ φ [Pa/m]
  std::array<Eigen::MatrixXcd, 3> velocity, velocity_floating;  ///< ∇φ, x, y, z [m/s per m]
  [[nodiscard]] bool floating() const { return elevation_floating.size() > 0; }
};

/// Assembles the response from the field-point potentials of one frequency: the fixed body is the
/// diffraction field; the floating body adds Σ_j iω ξ_j (φ_j, ∇φ_j) with ξ the motions per heading
/// (`motions` empty: fixed only).
[[nodiscard]] FieldPointResponse field_point_response(const FieldPointResult& field, double omega,
                                                      const std::vector<Vec3>& points, const Environment& environment,
                                                      const std::vector<Vec6c>& motions = {});

}  // namespace tethys::bem
