// Union of closed member solids and clipping by the free surface and symmetry planes, with the
// origin of every output triangle kept. A plain interface to the one CGAL translation unit
// (mesher/cgal_boolean.cpp): vectors of points and indices in, the same out.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <array>
#include <string>
#include <vector>

namespace tethys {

/// A closed triangle surface [m], triangles counter-clockwise seen from outside, with one tag per
/// triangle (>= 0, the caller's index of where the triangle came from).
struct TaggedSurface {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> tags;
};

/// Tags of output triangles that come from the clipping region rather than from a solid.
inline constexpr int kTagWaterplane = -1;     ///< on z = 0, inside the body: the interior waterplane
inline constexpr int kTagSymmetryX = -2;      ///< on x = 0 (the symmetry plane), inside the body
inline constexpr int kTagSymmetryY = -3;      ///< on y = 0
inline constexpr int kTagClipOther = -4;      ///< any other face of the clipping region (it was too small)

/// The part kept: z <= 0, and x >= 0 / y >= 0 when `half_x` / `half_y`.
struct ClipRegion {
  bool half_x{false};
  bool half_y{false};
};

struct BooleanResult {
  TaggedSurface surface;  ///< closed: member triangles plus the tagged faces of the clipping region
  /// The tags found in each connected part of the union before clipping (parts that do not
  /// touch); one entry when the solids form one body.
  std::vector<std::vector<int>> union_parts;
  std::string problem;    ///< empty on success; otherwise what CGAL could not do
};

/// Computes (solid_0 ∪ solid_1 ∪ ...) ∩ region with exact constructions (CGAL Epeck,
/// Polygon_mesh_processing corefinement), then rounds to double. A corefinement visitor carries
/// each triangle's tag to the pieces it is split into and to the copies in the output. Each solid
/// must be closed, oriented outward and free of self-intersections.
[[nodiscard]] BooleanResult union_and_clip(const std::vector<TaggedSurface>& solids, const ClipRegion& region);

}  // namespace tethys
