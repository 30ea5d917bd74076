// NAME_drift_damping.csv: the wave-drift damping (Aranha) of a run, written once all frequencies
// are solved (it needs ∂F̄/∂ω across them).
#pragma once

#include "bem/wave_drift_damping.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tethys::io {

/// Writes `omega,heading_deg,i,j,damping,body` (header line, then one row per frequency, heading,
/// i in 1, 2, 6 and j in 1, 2; SI: N s/m per m² of wave amplitude squared, yaw row N s per m²),
/// `body` = fixed or floating as the drift it came from. Throws tethys::InputError naming the path
/// when the file cannot be written.
void write_wave_drift_damping(const std::filesystem::path& file, const std::vector<double>& omega,
                              const std::vector<double>& heading_deg,
                              const std::vector<std::vector<bem::DriftDampingMatrix>>& damping, const std::string& body);

}  // namespace tethys::io
