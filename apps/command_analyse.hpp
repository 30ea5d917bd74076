// `tethys analyse MODEL.yaml --out DIR [--threads N]` and `tethys demo [--out DIR] [--threads N]`:
// model -> mesh (with lids) -> BEM (irregular-frequency removal on; NAME.1/.2/.3/.hst as `solve`
// writes them) -> motion (statics, natural periods, tether modes, RAOs) -> natural_periods.csv,
// tether_modes.csv, raos.csv, NAME.4; the demo runs the bundled ISSC TLP and writes report.html.
#pragma once

#include <string>
#include <vector>

namespace tethys::cli {

/// `args` are the words after "analyse"; `argv0` is the program's path (unused by analyse).
/// Returns the exit status: 0, 2 for bad input (one line on standard error), 1 for a failure.
int run_analyse_command(const std::vector<std::string>& args, const char* argv0);

/// `args` are the words after "demo". The model is meshes/issc_tlp.yaml found under $TETHYS_DATA
/// (the folder itself or its meshes/), next to the executable's source tree (../../meshes from
/// build/apps/tethys) or in the source tree the program was built from.
int run_demo_command(const std::vector<std::string>& args, const char* argv0);

[[nodiscard]] std::string analyse_usage();
[[nodiscard]] std::string demo_usage();

}  // namespace tethys::cli
