// Panel meshes of simple bodies with closed-form volumes (hemisphere, vertical cylinder, box), used
// as test and validation cases. Frame: global axes, z up, z = 0 the mean free surface.
#pragma once

#include "mesher/panel_mesh.hpp"

namespace tethys {

// All generators return hull panels (kind hull, member -1) with outward normals (vertices
// counter-clockwise seen from the fluid). Circle polygons have their vertices on the true circle,
// so the panelled body is the inscribed polyhedron and its volume is slightly smaller than the
// smooth body's (no area-preserving radius correction: keeping vertices on the surface keeps the
// geometry obvious, and the deficit is a known O(h^2) discretisation error).
// Every invalid argument (non-positive size or count) throws std::invalid_argument.

/// Floating hemisphere of `radius` [m] below z = 0, centre at the origin, open at the waterline.
/// `n_polar` divisions of the polar angle from the waterline (z = 0) to the bottom pole, uniform in
/// angle; `n_azimuth` divisions around. Quads everywhere except triangles at the pole; the
/// waterline vertices lie exactly at z = 0. Panels: n_polar * n_azimuth. Name "hemisphere".
[[nodiscard]] PanelMesh make_floating_hemisphere(double radius, int n_polar, int n_azimuth);

/// Truncated vertical cylinder of `radius` [m] from z = -draft to z = 0 [m], axis the z axis.
/// Side: n_azimuth x n_vertical quads, uniform in z. With `bottom`, a flat disc at z = -draft made
/// of n_radial_bottom rings (uniform in radius) of quads around a triangle fan at the centre;
/// without it, the side only (a bottom-mounted column standing on a sea bed at z = -draft).
/// Name "cylinder".
[[nodiscard]] PanelMesh make_vertical_cylinder(double radius, double draft, int n_azimuth, int n_vertical,
                                               int n_radial_bottom, bool bottom);

/// Rectangular box, open at z = 0: x in [-length/2, length/2], y in [-beam/2, beam/2],
/// z in [-draft, 0] [m]. nx, ny, nz uniform divisions along x, y, z (bottom nx*ny, each side
/// wall n_along*nz panels). Name "box".
[[nodiscard]] PanelMesh make_box(double length, double beam, double draft, int nx, int ny, int nz);

}  // namespace tethys
