// Reader of WAMIT's mean-drift files NAME.8 (momentum) and NAME.9 (pressure), Tethys's and WAMIT's:
// lines `PER BETA1 BETA2 I |Fbar| phase Re(Fbar) Im(Fbar)` (io/wamit_writer.hpp), blank-separated,
// Fortran 'D' exponents accepted, unidirectional rows (BETA1 = BETA2) only.
#pragma once

#include "bem/results.hpp"
#include "io/wamit_reader.hpp"

#include <filesystem>
#include <vector>

namespace tethys::io {

/// A NAME.8 or NAME.9 file, dimensional: F_i = Re(Fbar) ρ g L^(1+k) per unit wave amplitude squared
/// [N/m², N m/m²] (k = 1 for modes 4..6); modes the file leaves out are zero.
struct WamitMeanDrift {
  std::vector<double> omega;        ///< ω = 2π/PER [rad/s] in order of first appearance
  std::vector<double> heading_deg;  ///< headings [deg] in order of first appearance
  std::vector<std::vector<bem::Vec6>> drift;  ///< drift[f][h]
};

/// Throws tethys::InputError "FILE:LINE: ..." for a missing or malformed file, a mode outside
/// 1..6, a non-positive period, BETA1 ≠ BETA2 (bidirectional rows are not read), or a period
/// without a heading that another period has.
[[nodiscard]] WamitMeanDrift read_wamit_mean_drift(const std::filesystem::path& file, const WamitScales& scales);

}  // namespace tethys::io
