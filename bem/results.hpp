// Plain result values of the BEM: what io writes and tests compare. SI units, dimensional,
// about the body reference point, complex amplitudes per unit wave amplitude, e^{iωt} convention.
#pragma once

#include "bem/hydrostatics.hpp"

#include <Eigen/Core>

#include <complex>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace tethys::bem {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec6c = Eigen::Matrix<std::complex<double>, 6, 1>;

/// Water and gravity. depth = +infinity means deep water.
struct Environment {
  double rho{1025.0};     ///< [kg/m^3]
  double g{9.80665};      ///< [m/s^2]
  double depth{std::numeric_limits<double>::infinity()};  ///< [m]
  [[nodiscard]] bool infinite_depth() const { return !(depth < std::numeric_limits<double>::infinity()); }
};

/// Everything solved at one wave frequency.
struct FrequencyResult {
  double omega{0};        ///< wave frequency [rad/s]
  double wavenumber{0};   ///< k with ω² = g k tanh(k h) [1/m]
  Mat6 added_mass{Mat6::Zero()};         ///< A_ij [kg, kg m, kg m^2]
  Mat6 radiation_damping{Mat6::Zero()};  ///< B_ij [kg/s, ...]
  /// Excitation per heading, X_i [N/m, N m/m]: diffraction potential (Froude–Krylov + scattering).
  std::vector<Vec6c> excitation_diffraction;
  /// Excitation per heading from the Haskind relation (radiation potentials and incident wave).
  std::vector<Vec6c> excitation_haskind;
  /// Froude–Krylov part alone (incident-wave pressure), per heading.
  std::vector<Vec6c> froude_krylov;
  /// Radiation potentials φ_j per unit body velocity at the panel centroids, N × 6 [m²/s per m/s]
  /// (rotations per rad/s); the hybrid stage integrates them member by member.
  Eigen::MatrixXcd radiation_potential;
  /// Total diffraction potential φ_I + φ_S per unit wave amplitude at the centroids, N × headings.
  Eigen::MatrixXcd diffraction_potential;
  /// Mean wave drift force per unit wave amplitude squared [N/m², N m/m²] about the reference point,
  /// per heading, 6 components (those a method does not give are zero: the far field gives surge,
  /// sway and yaw). `fixed`: body held fixed; `floating`: body moving with its RAOs. Empty vectors:
  /// not computed in this run.
  struct MeanDriftSet {
    std::vector<Vec6> fixed, floating;
  };
  MeanDriftSet drift_momentum;  ///< far field, Maruo–Newman momentum (WAMIT NAME.8)
  MeanDriftSet drift_pressure;  ///< near field, Pinkster pressure integration (WAMIT NAME.9)
  /// Wall-clock seconds of this frequency's solve: influence-matrix assembly, LU factorisations and
  /// back-substitutions, and everything (assembly + LU + right-hand sides + forces).
  double assembly_seconds{0}, factorisation_seconds{0}, total_seconds{0};
};

/// A whole run: inputs that define it and the per-frequency results in solve order.
struct HydroDatabase {
  std::string name;
  Environment environment;
  Vec3 reference_point{Vec3::Zero()};
  std::vector<double> heading_deg;      ///< wave directions of propagation [deg]
  Hydrostatics hydrostatics;
  std::vector<FrequencyResult> frequencies;
  /// Added-mass limits A(ω → 0) and A(ω → ∞) [kg, kg m, kg m^2], when known (WAMIT's PER = -1 and
  /// PER = 0 rows of a .1 file); kept apart from `frequencies`, where ω is finite and positive.
  std::optional<Mat6> added_mass_zero_frequency;
  std::optional<Mat6> added_mass_infinite_frequency;
};

}  // namespace tethys::bem
