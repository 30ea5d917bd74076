// Response amplitude operators of the six rigid-body modes:
//   [−ω² (M + A(ω) + A_m) + iω (B(ω) + B_visc + B_extra) + C] ξ = λ (X(ω, β) + X_m + X_visc)
// per heading, with Morison inertia (A_m, X_m) on elements that ask for it and the quadratic drag
// of every Morison element linearised on the relative velocity (undisturbed wave kinematics plus
// current, minus body velocity): regular wave or stochastic for a sea state, iterated with
// under-relaxation until the linearised coefficients converge (SEAFLOATER, seed 000, after
// Krolikowski & Gay 1980). λ is the ULS load factor. docs/motion_theory.md §10.
#pragma once

#include "motion/hydro_coefficients.hpp"
#include "motion/morison.hpp"
#include "motion/spectra.hpp"
#include "motion/statics.hpp"

#include <vector>

namespace tethys::motion {

/// The linear equations of motion about the static-offset position, without the frequency-dependent
/// hydrodynamics (those come from HydroCoefficients).
struct LinearSystem {
  Mat6 mass{Mat6::Zero()};       ///< rigid body + extra [SI]
  Mat6 stiffness{Mat6::Zero()};  ///< total tangent stiffness C [SI]
  Mat6 damping{Mat6::Zero()};    ///< extra linear damping [SI]
  Vec3 origin{Vec3::Zero()};     ///< the (displaced) reference point the modes are about [m]
  std::vector<MorisonStrip> strips;  ///< Morison elements at the static-offset pose
};

/// Assembles the LinearSystem of `model` at the static offset `statics` (mass matrix about the
/// reference point, C = statics.tangent_stiffness, strips at statics.pose).
[[nodiscard]] LinearSystem linear_system(const MotionModel& model, const StaticResult& statics,
                                         const bem::Environment& environment);

enum class DragLinearisationKind { none, regular, stochastic };

struct RaoOptions {
  std::vector<double> omega;         ///< [rad/s], any order; solved sorted and without duplicates
  std::vector<double> heading_deg;   ///< wave directions [deg]
  DragLinearisationKind drag{DragLinearisationKind::none};
  double regular_wave_amplitude{1.0};  ///< regular: the wave amplitude ζa [m] the drag is linearised for
  WaveSpectrum spectrum;               ///< stochastic: S(ω) of the sea state (long-crested, per heading)
  CurrentProfile current;              ///< in the linearisation (Krolikowski & Gay)
  double load_factor{1.0};             ///< ULS factor on every excitation term
  double relaxation{0.5};              ///< new = old + r (computed − old)
  int max_iterations{200};
  double tolerance{1e-6};              ///< relative change of the linearised drag gains that ends it
};

struct HeadingRao {
  double heading_deg{0};
  std::vector<Vec6c> rao;              ///< per ω: ξ per unit wave amplitude [m/m, rad/m]
  std::vector<Mat6> viscous_damping;   ///< per ω: B_visc (the same for all ω when stochastic) [SI]
  std::vector<double> relative_velocity_sigma;  ///< stochastic: σ of the relative normal velocity per strip [m/s]
  int iterations{0};                   ///< stochastic: of the whole grid; regular: the largest per ω
  bool converged{true};
  double change{0};                    ///< last relative change of the gains
};

struct RaoResult {
  std::vector<double> omega;           ///< sorted [rad/s]
  std::vector<HeadingRao> headings;
};

/// Solves the RAOs. Throws std::invalid_argument for an empty grid, ω ≤ 0, a stochastic run without
/// a spectrum or a relaxation outside (0, 1].
[[nodiscard]] RaoResult solve_raos(const LinearSystem& system, const HydroCoefficients& hydro,
                                   const bem::Environment& environment, const RaoOptions& options);

/// `omega` with `per_resonance` frequencies added around each natural period in
/// [min_period, max_period] (seed 000: 21 around each resonance between 1.5 and 25 s), uniformly in
/// ω over ω_n (1 ± half_width); sorted, duplicates (relative 1e-9) removed. Infinite periods are skipped.
[[nodiscard]] std::vector<double> with_resonance_frequencies(std::vector<double> omega,
                                                             const std::vector<double>& natural_periods,
                                                             int per_resonance = 21, double half_width = 0.1,
                                                             double min_period = 1.5, double max_period = 25.0);

}  // namespace tethys::motion
