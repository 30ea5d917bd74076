// Readers of WAMIT-format hydrodynamic results — NAME.1 (added mass, damping), NAME.2 / NAME.3
// (Haskind / diffraction excitation), NAME.hst (hydrostatics) — Tethys's own and WAMIT's, so that
// a motion analysis can run on another code's database (e.g. the OpenFAST r-test WAMIT files).
//
// Line layouts (WAMIT User Manual ch. 4; the same that io/wamit_writer.hpp writes), blank-
// separated numbers, no header lines, blank lines ignored, Fortran 'D' exponents accepted:
//   NAME.1    PER I J Abar Bbar          PER = -1 (ω = 0) and PER = 0 (ω = ∞): PER I J Abar [Bbar]
//   NAME.2/.3 PER BETA I |Xbar| phase Re(Xbar) Im(Xbar)     (Re and Im are used; |X| and phase
//             are checked for being numbers only)
//   NAME.hst  I J Cbar
// PER is the wave period [s] (WAMIT's default IPEROUT = 1); BETA the heading [deg]. Re-
// dimensionalised with ρ, g and L = ULEN given by the caller (k = number of indices in 4..6):
//   A_ij = Abar ρ L^(3+k)      B_ij = Bbar ρ ω L^(3+k)      X_i = Xbar ρ g L^(2+k)
//   C_ij = Cbar ρ g L^(2+k)    ω = 2π / PER
// X is per unit wave amplitude with F(t) = Re{X e^{iωt}} (WAMIT's and Tethys's convention).
// A pair (I, J) or mode I that a file leaves out is zero (WAMIT omits zero pairs). One body only:
// modes 1..6. Every malformed line throws tethys::InputError "FILE:LINE: what is wrong".
#pragma once

#include "bem/results.hpp"

#include <filesystem>
#include <limits>
#include <optional>
#include <vector>

namespace tethys::io {

/// The dimensional scales a WAMIT file does not carry (they are in WAMIT's .out / input files).
struct WamitScales {
  double rho{1025.0};    ///< water density ρ [kg/m^3]
  double g{9.80665};     ///< gravity [m/s^2]
  double ulen{1.0};      ///< WAMIT's length scale L = ULEN [m]
  double depth{std::numeric_limits<double>::infinity()};  ///< water depth [m], for the wavenumbers
};

/// Contents of a NAME.1 file, dimensional.
struct WamitRadiation {
  std::vector<double> omega;                   ///< ω [rad/s] of the PER > 0 rows, in file order
  std::vector<bem::Mat6> added_mass;           ///< A(ω) per entry of omega [kg, kg m, kg m^2]
  std::vector<bem::Mat6> radiation_damping;    ///< B(ω) per entry of omega [kg/s, ...]
  std::optional<bem::Mat6> added_mass_zero_frequency;      ///< PER = -1 rows, A(ω → 0)
  std::optional<bem::Mat6> added_mass_infinite_frequency;  ///< PER = 0 rows, A(ω → ∞)
};

/// Contents of a NAME.2 or NAME.3 file, dimensional.
struct WamitExcitation {
  std::vector<double> omega;        ///< ω [rad/s] in order of first appearance
  std::vector<double> heading_deg;  ///< headings [deg] in order of first appearance
  /// excitation[f][h](i): X_i [N/m, N m/m] at omega[f], heading_deg[h]; every frequency has every
  /// heading (a missing one is an InputError).
  std::vector<std::vector<bem::Vec6c>> excitation;
};

/// Reads a NAME.1 file. Throws InputError (file and line) for a missing or malformed file, a mode
/// outside 1..6, a period other than -1 or 0 that is not positive, a pair given twice for a period.
[[nodiscard]] WamitRadiation read_wamit_radiation(const std::filesystem::path& file, const WamitScales& scales);

/// Reads a NAME.2 or NAME.3 file (same layout). Throws InputError as read_wamit_radiation, and
/// when a period lacks a heading that another period has.
[[nodiscard]] WamitExcitation read_wamit_excitation(const std::filesystem::path& file, const WamitScales& scales);

/// Reads a NAME.hst file: the restoring matrix C [N/m, N, N m] about the body reference point.
[[nodiscard]] bem::Mat6 read_wamit_hydrostatics(const std::filesystem::path& file, const WamitScales& scales);

/// Reads the WAMIT files of one body into a HydroDatabase. `stem` is DIR/NAME (an extension .1,
/// .2, .3 or .hst on it is dropped). NAME.1 must exist; NAME.3 (→ excitation_diffraction),
/// NAME.2 (→ excitation_haskind) and NAME.hst (→ hydrostatics.stiffness) are read when present.
/// frequencies follow NAME.1's order (PER > 0 rows), with the wavenumber from the dispersion
/// relation at scales.depth; the PER = -1 / 0 rows go to added_mass_zero_frequency /
/// added_mass_infinite_frequency. An excitation file's periods must be among NAME.1's (matched
/// to 1e-6 relative); NAME.1 periods without excitation lines keep empty excitation vectors.
/// NAME.2 and NAME.3 must list the same headings. Not in WAMIT's files, hence left as defaults:
/// froude_krylov (empty), the potentials (empty), the hydrostatics other than the stiffness (0),
/// reference_point (0). name = NAME, environment = {scales.rho, scales.g, scales.depth}.
[[nodiscard]] bem::HydroDatabase read_wamit(const std::filesystem::path& stem, const WamitScales& scales);

}  // namespace tethys::io
