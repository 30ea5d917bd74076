// Writer of WAMIT low-order geometry files (.gdf), the mesh format WAMIT, HAMS and Capytaine read.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <string>

namespace tethys::io {

/// Writes all panels of `mesh` (hull and lid alike, global axes, [m]) to `path` as a low-order GDF
/// with ISX = ISY = 0: a header line naming the mesh, `ULEN GRAV`, `0 0`, NPAN, then 4 vertices per
/// panel, one `x y z` line each, a triangle with its last vertex repeated; %.9g precision (about
/// 1e-9 relative, well below any panel size). Throws InputError if the file cannot be written.
void write_gdf(const PanelMesh& mesh, const std::string& path, double ulen = 1, double gravity = 9.80665);

}  // namespace tethys::io
