// Frequency-domain hydrodynamic coefficients at any frequency and heading, interpolated from a
// HydroDatabase: added mass A(ω), radiation damping B(ω), excitation X(ω, β).
// Interpolation (docs/motion_theory.md §5): piecewise linear in ω between solved frequencies
// (SEAFLOATER's practice, seed 000: "linear interpolations between data points"), so it is monotone
// between data points and never overshoots; outside the solved range the nearest solved value is
// used (no extrapolation). X is interpolated in its real and imaginary parts, linearly in heading
// between solved headings (periodic over 360°).
#pragma once

#include "bem/results.hpp"
#include "motion/model.hpp"

#include <vector>

namespace tethys::motion {

class HydroCoefficients final {
 public:
  /// Copies what it needs from `database` (frequencies sorted by ω; duplicates must agree).
  /// An empty database gives zero A, B and X (a body with Morison terms only). Throws
  /// std::invalid_argument if an excitation vector's length differs from the headings'.
  explicit HydroCoefficients(const bem::HydroDatabase& database);

  [[nodiscard]] Mat6 added_mass(double omega) const;          ///< [kg, kg m, kg m²]
  [[nodiscard]] Mat6 radiation_damping(double omega) const;   ///< [kg/s, ...]
  /// Excitation per unit wave amplitude [N/m, N m/m] (diffraction potential; zero if the database
  /// has none). Throws InputError if heading_deg lies outside the solved headings and they do not
  /// cover the circle (a single heading only matches itself, to 1e-9 deg).
  [[nodiscard]] Vec6c excitation(double omega, double heading_deg) const;

  [[nodiscard]] const std::vector<double>& omega() const { return omega_; }
  [[nodiscard]] bool empty() const { return omega_.empty(); }

 private:
  /// Index i and weight w with value = (1 − w) v[i] + w v[i+1] (i+1 clamped).
  void bracket(double omega, std::size_t& i, double& w) const;
  [[nodiscard]] Vec6c excitation_at(std::size_t f, double heading_deg) const;

  std::vector<double> omega_;
  std::vector<Mat6> added_mass_, damping_;
  std::vector<std::vector<Vec6c>> excitation_;  ///< [frequency][heading]
  std::vector<double> heading_deg_;
};

}  // namespace tethys::motion
