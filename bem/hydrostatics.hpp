// Hydrostatics of a wetted panel mesh: displaced volume, centre of buoyancy, waterplane properties
// and the hydrostatic restoring matrix, all from surface integrals (Gauss divergence theorem).
#pragma once

#include "mesher/panel_mesh.hpp"

#include <Eigen/Core>

namespace tethys::bem {

using Mat6 = Eigen::Matrix<double, 6, 6>;

struct Hydrostatics {
  double volume{0};             ///< displaced volume [m^3]: the z estimate ∫ z n_z dS (lid-independent)
  Vec3 volume_xyz{Vec3::Zero()};///< the three estimates ∫x n_x, ∫y n_y, ∫z n_z [m^3]; unequal = open mesh
  Vec3 centre_of_buoyancy{Vec3::Zero()};  ///< [m], global axes
  double waterplane_area{0};    ///< [m^2]
  Vec3 waterplane_centre{Vec3::Zero()};   ///< centre of flotation (z = 0) [m]
  double waterplane_ixx{0};     ///< ∫∫ y^2 dA about the reference point [m^4]
  double waterplane_iyy{0};     ///< ∫∫ x^2 dA about the reference point [m^4]
  double waterplane_ixy{0};     ///< ∫∫ x y dA about the reference point [m^4]
  /// Hydrostatic (buoyancy and waterplane) restoring about the reference point [SI]; no gravity
  /// terms of the body mass (those come with the mass properties, as in WAMIT's .hst for HydroDyn).
  Mat6 stiffness{Mat6::Zero()};
};

/// Computes the hydrostatics of the hull panels of `mesh` (lid panels are ignored) about
/// `reference_point` [m], with density rho [kg/m^3] and gravity g [m/s^2].
[[nodiscard]] Hydrostatics compute_hydrostatics(const PanelMesh& mesh, double rho, double g,
                                                const Vec3& reference_point);

}  // namespace tethys::bem
