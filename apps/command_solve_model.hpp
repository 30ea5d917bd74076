// `tethys solve MODEL.yaml --out DIR`: meshes the space-frame model (with lids), solves the BEM
// over the model's frequencies and headings (command-line flags win over the model's values),
// and writes the WAMIT files and, from the hybrid step, members_*.csv and moment_corrections.csv.
#pragma once

#include "apps/cli_options.hpp"

namespace tethys::cli {

/// Exit status as solve_mesh's: 0, 2 bad input (one line on standard error), 1 failure.
int solve_model(const SolveOptions& options);

}  // namespace tethys::cli
