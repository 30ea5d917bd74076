// Writers of the sea-state statistics (docs/file_formats.md "Statistics"):
//   statistics.csv   sea_state,response,sigma,tz_s,mpm,unit,mean,sigma_slow_drift,sigma_wind_gust,
//                    sigma_low_frequency,tz_low_frequency_s,mpm_low_frequency,max,min,hs_m,tp_s,probability
//                    one row per sea state and response; sigma/tz_s/mpm are the wave-frequency
//                    (first-order) σ, mean zero-crossing period and Rayleigh most probable maximum;
//                    max/min = mean ± the combined WF + LF extreme; a value that does not apply is empty
//   statistics.json  per sea state: its parameters, mean loads, damping, notes, every response row,
//                    the air gaps and tether extremes
//   tether_mispositioning.csv  case,tether,target_tension_n,tension_n,incremental_n
// SI units, numbers with 10 significant digits.
#pragma once

#include "motion/sea_state_analysis.hpp"

#include <filesystem>
#include <vector>

namespace tethys::io {

// Each writer creates or truncates its file (and the parent directory), throws InputError naming
// the path when it cannot, std::runtime_error when a write fails.

void write_statistics_csv(const std::filesystem::path& file, const std::vector<motion::SeaStateStatistics>& results);

void write_statistics_json(const std::filesystem::path& file, const std::vector<motion::SeaStateStatistics>& results);

void write_mispositioning_csv(const std::filesystem::path& file, const std::vector<motion::MispositioningRow>& rows);

}  // namespace tethys::io
