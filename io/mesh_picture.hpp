// A picture of a panel mesh coloured by member, as inline SVG for the report: an axonometric view
// (azimuth and elevation of the eye), panels facing away from the eye left out, the rest painted
// far to near (painter's algorithm on the panel centroids, adequate for the convex-per-member
// hulls of a space frame with panels much smaller than the body), each in its member's colour
// shaded by the cosine between its normal and the view direction; lids in grey. No scripts, no
// network: the file stays self-contained.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <map>
#include <string>

namespace tethys::io {

struct MeshView {
  double azimuth_deg{-35};   ///< eye direction about z from +x [deg]
  double elevation_deg{25};  ///< eye above the horizon [deg]
  int width{640}, height{460};  ///< [px]
};

/// The SVG element: one <path> per visible panel (class "panel", data-member = its member id),
/// a legend entry per member present ("member_names" gives the text; an id without a name is
/// written "member ID", 0 "hull"), a title. An empty mesh gives a picture that says so.
[[nodiscard]] std::string mesh_picture_svg(const PanelMesh& mesh, const std::map<int, std::string>& member_names,
                                           const MeshView& view = {});

}  // namespace tethys::io
