// Pre-flight checks of a panel mesh before a BEM solve: hard errors (InputError naming the panel)
// for meshes that would give nonsense, warnings for meshes that are merely suspicious.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <limits>
#include <string>
#include <vector>

namespace tethys {

struct MeshCheckOptions {
  double depth = std::numeric_limits<double>::infinity();  ///< water depth h [m]; sea bed at z = -h
  double waterline_tolerance = 1e-6;  ///< how far [m] a vertex may lie above z = 0 (or below the sea bed)
};

/// The three divergence-theorem estimates of the displaced volume [m^3] over the hull panels (lid
/// panels excluded): (∫ x n_x dS, ∫ y n_y dS, ∫ z n_z dS). Exact for flat panels; for a body cut
/// by z = 0 all three equal the volume, because the missing waterplane has n_x = n_y = 0 and z = 0.
[[nodiscard]] Vec3 divergence_volumes(const PanelMesh& mesh);

/// Checks `mesh` (global axes, z = 0 the free surface) and throws tethys::InputError, one line
/// naming the mesh and the 1-based panel index (the order of the file), for: an empty mesh,
/// non-finite coordinates, zero-area panels, vertices above z = 0 by more than the tolerance, a
/// negative displaced volume (vertex order reversed: normals into the body), and a sea bed above
/// the lowest vertex. Returns warnings (one line each) for an open mesh or inconsistent normals
/// (the three volume estimates disagree by more than 1%).
/// A mesh that reaches the sea bed (a bottom-mounted column) is closed by the sea bed, which is not
/// panelled: for it ∫ z n_z dS misses h times the footprint area, so only the x and y estimates
/// are used there.
[[nodiscard]] std::vector<std::string> check_mesh(const PanelMesh& mesh, const MeshCheckOptions& options = {});

}  // namespace tethys
