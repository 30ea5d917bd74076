// Panel -> member assignment for meshes made elsewhere (STL/OBJ/PLY/GDF/NEMOH): each point is given
// to the member whose solid contains it or whose surface is nearest, with Embree doing the ray and
// closest-point queries (mesher/embree_assignment.cpp, the only file that includes Embree).
#pragma once

#include "mesher/member_panelling.hpp"
#include "mesher/panel_mesh.hpp"

#include <vector>

namespace tethys {

/// A point to assign: a panel centroid, its outward normal and its size [m] (normal zero: no
/// normal test).
struct AssignmentQuery {
  Vec3 point{Vec3::Zero()};
  Vec3 normal{Vec3::Zero()};
  double size{0};
};

/// For each query [m, global axes]: the member whose solid contains the point (ray parity) with
/// the best fit among those, else the member that fits best if its surface is within its `reach`
/// [m] (one value per solid), else MemberId{0} ("hull"). The fit of a solid's face is its
/// distance d plus size (1 - n_panel . n_face) / 2, so that a panel goes to the surface it lies
/// along rather than to a nearer one it crosses (a pontoon wall next to a column). Distances are
/// computed in double on the solids' own faces; Embree (single precision) finds the candidates.
[[nodiscard]] std::vector<MemberId> nearest_members(const std::vector<AssignmentQuery>& queries,
                                                    const std::vector<MemberSolid>& solids, const std::vector<double>& reach);

}  // namespace tethys
