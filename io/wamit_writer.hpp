// WAMIT-format output of a BEM run: NAME.1 (added mass, damping), NAME.2 (Haskind excitation),
// NAME.3 (diffraction excitation) streamed one period at a time, and NAME.hst (hydrostatics).
//
// File layout (WAMIT User Manual, ch. 4; the column widths are those of the WAMIT files HydroDyn
// reads, e.g. OpenFAST r-test semi_1body.{1,3,hst}). Every line ends with '\n'; no header lines.
//
//   NAME.1    printf("%14.6E%6d%6d%14.6E%14.6E\n", PER, I, J, Abar, Bbar)
//             limits: PER = -1 for ω = 0 and PER = 0 for ω = ∞, written without the Bbar column
//             ("%14.6E%6d%6d%14.6E\n").
//   NAME.2/.3 printf("%14.6E%14.6E%6d%14.6E%14.6E%14.6E%14.6E\n",
//                    PER, BETA, I, |Xbar|, phase, Re Xbar, Im Xbar)
//   NAME.hst  printf("%6d%6d %14.6E\n", I, J, Cbar)
//   NAME.8/.9 printf("%14.6E%14.6E%14.6E%6d%14.6E%14.6E%14.6E%14.6E\n",
//                    PER, BETA1, BETA2, I, |Fbar|, phase, Re Fbar, Im Fbar)
//             mean drift (.8 momentum: I = 1, 2, 6; .9 pressure: I = 1..6), BETA1 = BETA2 = the
//             heading (unidirectional), Im = 0 and phase 0 or 180 (the mean force is real);
//             Fbar_i = F_i / (ρ g L^(1+k)) per unit wave amplitude squared, k = 0, 1.
//   NAME.6p   printf("%14.6E%14.6E%6d%14.6E%14.6E%14.6E%14.6E\n", PER, BETA, IPOINT, |η|, phase, Re η, Im η)
//             free-surface elevation per unit wave amplitude at the field points on z = 0.
//   NAME.5p   printf("%14.6E%14.6E%6d" + 4 × "%14.6E%14.6E%14.6E%14.6E" + "\n", PER, BETA, IPOINT,
//                    then |·|, phase, Re, Im of pbar, ubar, vbar, wbar)
//             pressure pbar = p/(ρ g A) and velocity (u, v, w)bar = V/(A ω) (WAMIT's forms) at the
//             submerged field points. IPOINT counts the points of the input from 1, over both files.
//
// PER = 2π/ω [s]; BETA = heading [deg] (direction of propagation, counter-clockwise from +x);
// phase = atan2(Im, Re) [deg] in (-180, 180], so X = |X| e^{i phase} with the e^{iωt} convention.
// Non-dimensional forms with L = ULEN, ρ, g of the run (k = number of rotational indices 4..6):
//   Abar_ij = A_ij / (ρ L^(3+k))          Bbar_ij = B_ij / (ρ ω L^(3+k))       k = 0, 1, 2
//   Xbar_i  = X_i  / (ρ g L^(2+k))        (X per unit wave amplitude)          k = 0, 1
//   Cbar_ij = C_ij / (ρ g L^(2+k))        (k = 0 for (3,3), 1 for (3,4), 2 for (4,4), ...)
// Lines of one period: .1 has I outer, J inner (1..6), and only the pairs whose Abar or Bbar exceeds
// 1e-12 × the largest |diagonal| of that matrix (WAMIT leaves zero pairs out); the six diagonal
// pairs are always written. .2/.3 have heading outer, all six modes inner. .hst has all 36 pairs.
#pragma once

#include "bem/hydrostatics.hpp"
#include "bem/field_point_response.hpp"
#include "bem/results.hpp"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tethys::io {

/// Writes one body's results in WAMIT's formats, period by period, flushing after each so that a
/// long run never loses finished work. Owns the open files; not copyable.
class WamitWriter final {
 public:
  /// Creates `directory` if needed and NAME.1, NAME.2, NAME.3 in it (truncated; with `append`,
  /// opened for appending, as `tethys solve --resume` continues a run). `heading_deg`
  /// lists the headings [deg] in the order of FrequencyResult's excitation vectors; `ulen` [m] is
  /// WAMIT's length scale L (> 0). Throws tethys::InputError naming the path when a directory or
  /// file cannot be created, std::invalid_argument for non-positive rho, g or ulen.
  WamitWriter(const std::filesystem::path& directory, const std::string& name,
              const bem::Environment& environment, std::vector<double> heading_deg, double ulen = 1.0,
              bool append = false);

  WamitWriter(const WamitWriter&) = delete;
  WamitWriter& operator=(const WamitWriter&) = delete;

  /// Appends the lines of one frequency to NAME.1, NAME.2 (excitation_haskind) and NAME.3
  /// (excitation_diffraction) and flushes the three files. ω = 0 and ω = +∞ are written as WAMIT's
  /// PER = -1 and PER = 0 limit rows of NAME.1 only. An excitation vector that is empty (not
  /// computed) writes nothing to its file; one of any other length than the headings throws
  /// std::invalid_argument. Throws std::runtime_error if a write fails (disk full, ...).
  void write(const bem::FrequencyResult& result);

  /// Writes NAME.hst (created or truncated) from the dimensional restoring matrix [SI].
  void write_hydrostatics(const bem::Hydrostatics& hydrostatics);

  /// Appends the mean drift of one frequency: NAME.8 from result.drift_momentum and NAME.9 from
  /// result.drift_pressure, the freely floating body when it was computed, else the body held
  /// fixed; with both, the fixed body also to NAME_fixed.8/.9. Files are created on the first call
  /// with drift (truncated, or appended with `append`). Nothing when no drift was computed.
  void write_drift(const bem::FrequencyResult& result);

  /// Appends the field-point lines of one frequency to NAME.6p (points with z = 0: elevation) and
  /// NAME.5p (points below: pressure and velocity), the freely floating body's fields when they
  /// were computed, else the fixed body's. The files are created on the first call.
  void write_field_points(const bem::FieldPointResponse& response);

  /// Path of the file with this extension ("1", "2", "3", "hst") in the output directory.
  [[nodiscard]] std::filesystem::path path(const std::string& extension) const;

 private:
  void write_excitation(std::ofstream& file, const std::string& extension, double period,
                        const std::vector<bem::Vec6c>& excitation);

  std::filesystem::path directory_;
  std::string name_;
  bem::Environment environment_;
  std::vector<double> heading_deg_;
  double ulen_;
  std::ofstream added_mass_;  ///< NAME.1
  std::ofstream haskind_;     ///< NAME.2
  std::ofstream diffraction_; ///< NAME.3
  bool append_;
  std::ofstream drift_momentum_, drift_pressure_;               ///< NAME.8, NAME.9 (opened on first use)
  std::ofstream drift_momentum_fixed_, drift_pressure_fixed_;   ///< NAME_fixed.8/.9
  std::ofstream elevation_, kinematics_;                        ///< NAME.6p, NAME.5p
};

}  // namespace tethys::io
