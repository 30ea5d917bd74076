// Reader of the field-point list of `tethys solve --field-points FILE.csv`: one point per line.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <filesystem>
#include <vector>

namespace tethys::io {

/// Reads `x,y,z` [m] per line after one header line (any text; its first field must not be a
/// number); blank lines and lines starting with '#' are skipped. Throws tethys::InputError naming
/// the file and line for a missing file, a line without exactly three finite numbers, a point
/// above the free surface (z > 0), or a file without points.
[[nodiscard]] std::vector<Vec3> read_field_points(const std::filesystem::path& file);

}  // namespace tethys::io
