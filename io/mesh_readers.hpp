// Readers of panel-mesh files: WAMIT low-order GDF, NEMOH .dat, and STL/OBJ/PLY through assimp.
// Every problem with a file throws tethys::InputError with one line naming the file and line.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <string>

namespace tethys::io {

/// A mesh as read from a file, symmetry already expanded (`mesh` is the full body), with the
/// file's own scales. Coordinates are dimensional [m] in the file's (global) axes, z = 0 the mean
/// free surface.
struct MeshFile {
  PanelMesh mesh;
  double ulen{1};            ///< the file's length scale ULEN [m] (GDF; 1 for other formats)
  double gravity{9.80665};   ///< the file's gravity GRAV [m/s^2] (GDF; the default otherwise)
  bool isx{false}, isy{false};  ///< the file gave only the x >= 0 (isx) / y >= 0 (isy) part
};

/// WAMIT low-order geometry file (.gdf): header text, `ULEN GRAV`, `ISX ISY`, `NPAN`, then 4
/// vertices (x y z) per panel, 12 numbers per panel in any line layout. Coordinates are already
/// dimensional (ULEN is kept, not applied). ISX = 1 (ISY = 1): the file holds the x >= 0 (y >= 0)
/// half and the mirror image about x = 0 (y = 0) is appended; the mesh is flagged symmetric about
/// the yz (xz) plane. The first NPAN panels of the result are the file's, in its order. A quad
/// with two coincident vertices is read as a triangle. Mesh name = file stem.
[[nodiscard]] MeshFile read_gdf(const std::string& path);

/// NEMOH mesh (.dat): `2 ISYM`, then node lines `id x y z` up to a line `0 0 0 0`, then panel
/// lines of 4 node ids (1-based, as in the node lines) up to `0 0 0 0`. NEMOH lists vertices in
/// the same order as WAMIT (normals out of the body), so no reordering. ISYM = 1: the file holds
/// the y >= 0 half; the mirror about y = 0 is appended (isy). Mesh name = file stem.
[[nodiscard]] MeshFile read_nemoh(const std::string& path);

/// Triangle or quad mesh (STL, OBJ, PLY) through assimp, in metres, vertex order counter-clockwise
/// seen from outside (the STL/OBJ convention). Vertices are welded by position (to 1e-9 of the
/// bounding-box size) because assimp's STL import leaves them unwelded. Mesh name = file stem.
[[nodiscard]] MeshFile read_triangle_mesh(const std::string& path);

/// Dispatches on the extension (case-insensitive): .gdf, .dat/.nemoh, .stl/.obj/.ply; any other
/// extension throws InputError.
[[nodiscard]] MeshFile read_mesh(const std::string& path);

}  // namespace tethys::io
