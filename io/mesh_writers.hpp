// Writers of the space-frame mesher's outputs: the panel->member table, the member table, the
// quality report, VTK PolyData for ParaView, and STL/OBJ/PLY through assimp. Formats:
// docs/file_formats.md ("Mesher outputs"). Every failure throws InputError naming the file.
#pragma once

#include "bem/results.hpp"
#include "mesher/spaceframe_mesher.hpp"

#include <string>
#include <vector>

namespace tethys::io {

/// `panel_members.csv`: header `panel,member,is_lid,file_index,x,y,z,area`, one row per panel of
/// `mesh` in its order (panel 1-based); file_index is the 1-based index of the panel in NAME.gdf
/// (hull) or NAME_lid.gdf (lid), as `write_mesher_outputs` writes them; x, y, z the centroid [m],
/// area [m^2].
void write_panel_members_csv(const PanelMesh& mesh, const std::string& path);

/// `members.csv`: header `member,name,kind,mirror_of,hull_panels,lid_panels,wetted_area,
/// displaced_volume,waterplane_area,section_area_a,section_area_b,xa,ya,za,xb,yb,zb` (SI).
void write_members_csv(const std::vector<MemberTableRow>& members, const std::string& path);

/// The quality report as text (one `key: value` or sentence per line).
[[nodiscard]] std::string quality_report(const SpaceFrameMesh& result);

/// VTK XML PolyData (.vtp, ASCII): the panels as polygons with cell data `member` (Int32),
/// `kind` (Int32: 0 hull, 1 lid), `area` [m^2] and `normal`.
void write_vtp(const PanelMesh& mesh, const std::string& path);

/// VTK XML PolyData (.vtp, ASCII) of the hull panels of `mesh` (lid panels left out: the solver's
/// potentials live on the hull, in mesh order) with the panel pressures of one frequency for
/// ParaView. Cell data: `member` (Int32), `area` [m^2]; for each rigid-body mode j = 1..6
/// (surge..yaw) `radiation_pressure_abs_<mode>` and `radiation_pressure_phase_<mode>`: the
/// pressure per unit motion amplitude [Pa/m, Pa/rad], p = −iωρ (iω φ_j) = ω²ρ φ_j with φ_j per
/// unit velocity; for each heading β `diffraction_pressure_abs_<β>deg` and `..._phase_<β>deg`: the
/// pressure of the fixed body in a wave of unit amplitude [Pa/m], p = −iωρ (φ_I + φ_S). Phases in
/// degrees in [−180, 180], e^{iωt} convention (WAMIT's). Field data `omega` [rad/s]. Throws
/// InputError naming the file when it cannot be written, std::invalid_argument when `result` holds
/// no potentials or does not match the mesh or the headings.
void write_pressure_vtp(const PanelMesh& mesh, const bem::FrequencyResult& result, const std::vector<double>& heading_deg,
                        double rho, const std::string& path);

/// STL, OBJ or PLY through assimp (`format` "stl", "obj" or "ply"), quads split into triangles,
/// hull and lid panels alike, counter-clockwise seen from the fluid.
void write_triangle_mesh(const PanelMesh& mesh, const std::string& path, const std::string& format);

/// Writes everything `tethys mesh` produces into `directory` (created if needed): NAME.gdf (hull),
/// NAME_lid.gdf (lid, if any), panel_members.csv, members.csv, NAME.vtp, NAME_quality.txt, and
/// NAME.<format> when `format` is not empty. Returns the paths written, in that order.
std::vector<std::string> write_mesher_outputs(const SpaceFrameMesh& result, const std::string& directory,
                                              const std::string& format = "");

}  // namespace tethys::io
