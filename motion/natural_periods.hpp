// Natural periods and mode shapes of the platform: the eigenvalue problem
// [C − ω² (M + A(ω))] φ = 0 with frequency-dependent added mass, iterated per mode as SEAFLOATER
// does (seed 000): first with A at 15 s, then for each of the six modes with A at its own period,
// until that period converges. docs/motion_theory.md §9.
#pragma once

#include "motion/model.hpp"

#include <array>
#include <functional>

namespace tethys::motion {

struct NaturalPeriodOptions {
  double start_period{15.0};   ///< period of the first added mass [s] (seed 000)
  int max_iterations{50};
  double tolerance{1e-6};      ///< relative change of a period that ends its iteration
};

struct NaturalMode {
  int dof{0};                      ///< 0..5: the mode the eigenvector is assigned to (surge..yaw)
  double period{0};                ///< [s]; +inf for a mode without stiffness (free yaw, ...)
  Vec6 shape{Vec6::Zero()};        ///< eigenvector, largest component +1
  Vec6 energy_fraction{Vec6::Zero()};  ///< φ_i ((M+A)φ)_i / φᵀ(M+A)φ per dof: how pure the mode is
  int iterations{0};
  bool converged{false};
};

/// Modes indexed by dof: modes[2] is the heave mode.
struct NaturalPeriods {
  std::array<NaturalMode, 6> modes;
};

/// Eigenvectors are assigned one-to-one to the six dofs maximising the summed energy fractions.
/// `added_mass(ω)` gives A [SI] at ω [rad/s] (HydroCoefficients::added_mass, or a constant).
/// Throws std::invalid_argument if M + A is singular.
[[nodiscard]] NaturalPeriods natural_periods(const Mat6& mass, const Mat6& stiffness,
                                             const std::function<Mat6(double omega)>& added_mass,
                                             const NaturalPeriodOptions& options = {});

}  // namespace tethys::motion
