// `tethys mesh MODEL.yaml --out DIR [--format stl|obj|ply]`: panels a space-frame model and writes
// the mesh, the panel->member and member tables, the VTK file and the quality report.
#pragma once

#include <string>
#include <vector>

namespace tethys::cli {

/// Runs `tethys mesh` with the arguments after the word "mesh". Prints one line per problem on
/// standard error ("tethys: ..."); returns the exit status (0, 2 for bad input, 1 otherwise).
[[nodiscard]] int run_mesh_command(const std::vector<std::string>& args);

/// The usage text of `tethys mesh`.
[[nodiscard]] std::string mesh_usage();

}  // namespace tethys::cli
