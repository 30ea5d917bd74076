// Slow drift: the mean wave drift coefficients of the BEM, the mean drift load of a sea state,
// Newman's approximation of the difference-frequency force spectrum, Aranha's wave-drift damping,
// and the low-frequency 6-DOF response to the drift and wind-gust forces (docs/motion_theory.md §16).
#pragma once

#include "bem/results.hpp"
#include "motion/model.hpp"
#include "motion/spectra.hpp"
#include "motion/spreading.hpp"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace tethys::motion {

/// Mean drift coefficients D(ω, β) [N/m², N m/m²] (mean load per unit wave amplitude squared)
/// from a HydroDatabase, about its reference point. Per frequency the first non-empty set of
/// momentum.floating, momentum.fixed, pressure.floating, pressure.fixed is used (far field first:
/// it converges faster with the mesh); none anywhere: empty(), and every value is zero.
class DriftCoefficients final {
 public:
  explicit DriftCoefficients(const bem::HydroDatabase& database);

  [[nodiscard]] bool empty() const { return omega_.empty(); }
  /// Which set was used, e.g. "momentum (floating)", or "none" (several: joined by " + ").
  [[nodiscard]] const std::string& source() const { return source_; }

  /// D at (ω, β): linear in ω between solved frequencies, linearly to zero at ω = 0 below the
  /// first (long waves are not reflected), the last value above the last (the short-wave limit is
  /// constant); linear in heading between solved headings (periodic when they cover the circle).
  /// Throws InputError for a heading outside the solved ones (a single one matches only itself).
  [[nodiscard]] Vec6 at(double omega, double heading_deg) const;
  /// ∂D/∂ω [N s/m², ...] of that interpolant (the slope of the segment; zero above the last ω).
  [[nodiscard]] Vec6 derivative(double omega, double heading_deg) const;

 private:
  [[nodiscard]] Vec6 at_frequency(std::size_t f, double heading_deg) const;
  std::vector<double> omega_;
  std::vector<std::vector<Vec6>> value_;  ///< [frequency][heading]
  std::vector<double> heading_deg_;
  std::string source_;
};

/// Heading-weighted drift coefficients D̄(ω) = Σ_h w_h D(ω, β_h) of a spread sea.
[[nodiscard]] Vec6 mean_drift_coefficient(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings,
                                          double omega);

/// Mean drift load F̄ = 2 ∫ S(ω) D̄(ω) dω [N, N m] by the trapezoidal rule on the sorted grid `omega`.
[[nodiscard]] Vec6 mean_drift_load(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings,
                                   const WaveSpectrum& spectrum, const std::vector<double>& omega);

/// Newman's approximation of the one-sided spectral matrix of the slowly varying drift load at the
/// difference frequency μ [rad/s] (Pinkster 1980; Faltinsen 1990 §5):
///   S_F,ij(μ) = 8 ∫ S(ω) S(ω + μ) D̄_i(ω + μ/2) D̄_j(ω + μ/2) dω        [N² s/rad, ...]
/// over ω in [omega.front(), omega.back() − μ] by the trapezoidal rule on `points` uniform points.
/// The directions of a spread sea are not made to interact: D̄ is the heading-weighted coefficient.
[[nodiscard]] Mat6 newman_force_spectrum(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings,
                                         const WaveSpectrum& spectrum, double omega_min, double omega_max, double mu,
                                         int points = 400);

/// The same from D̄ given as a function, for tests and other drift models.
using DriftFunction = std::function<Vec6(double omega)>;
[[nodiscard]] Mat6 newman_force_spectrum(const DriftFunction& drift, const WaveSpectrum& spectrum, double omega_min,
                                         double omega_max, double mu, int points = 400);

/// Wave-drift damping of the horizontal translations (Aranha 1994, deep water; Clark, Malenica &
/// Molin 1993; the formula is bem::aranha_damping_row, shared with bem's per-frequency table),
/// per unit amplitude², for the surge and sway forces and the yaw moment (i = 1, 2, 6)
/// against the surge and sway velocity (j = 1, 2):
///   B_ij(ω, β) = (ω/g) [(ω ∂D_i/∂ω + 4 D_i) n_j + 2 ∂D_i/∂β t_j],  n = (cos β, sin β), t = (−sin β, cos β),
/// and for the sea state B_wd = Σ_h w_h 2 ∫ S(ω) B(ω, β_h) dω [N s/m, N s]. ∂D/∂β by differences of
/// the heading interpolant (zero with a single heading). A negative surge or sway diagonal (possible
/// where D falls steeply with ω) is floored at zero with its row's coupling, so that it never feeds
/// the slow drift. Yaw-rate damping is not given by Aranha's formula and is left zero.
[[nodiscard]] Mat6 wave_drift_damping(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings,
                                      const WaveSpectrum& spectrum, const std::vector<double>& omega, double g);

/// The low-frequency equations of motion [−μ²M + iμB + C] x = F at the difference frequencies.
struct LowFrequencySystem {
  Mat6 mass{Mat6::Zero()};       ///< rigid body + added mass at the lowest solved frequency [SI]
  Mat6 damping{Mat6::Zero()};    ///< viscous + wave drift + aerodynamic + extra [SI]
  Mat6 stiffness{Mat6::Zero()};  ///< the tangent stiffness at the sea state's static offset [SI]
};

/// Response spectra of linear combinations of the 6 DOF to a low-frequency load.
struct LowFrequencyResponse {
  std::vector<double> mu;                   ///< sorted difference frequencies [rad/s]
  /// spectrum[c][k]: combination c at mu[k] [unit² s/rad] for the drift load, the gust load and their sum
  std::vector<std::vector<double>> drift, wind, total;
  std::vector<std::vector<double>> quasi_static;  ///< the total load through C⁻¹ alone (μ = 0 transfer)
};

/// The DOFs without restoring (C_dd ≤ 0): a freely floating body's surge, sway and yaw. Their
/// low-frequency response is that of a damped free mass, (−μ²M + iμB) x = F.
[[nodiscard]] std::array<bool, 6> unrestrained_dofs(const LowFrequencySystem& system);

/// Grid of difference frequencies for the low-frequency response: `uniform` points on (0, mu_max],
/// plus, around each undamped natural frequency of (M, C) below mu_max, points at relative offsets
/// ±10^(−4 … −0.3) (the resonance peaks of a lightly damped system are 2ζ ω_n wide). With a DOF
/// without restoring and duration T > 0, also 24 points per period of cos μT up to
/// excursion_switch_frequency(T) and 200 geometric ones from there to 50 times it (the excursion
/// integral below, whose integrand varies on the scale 1/T and then like 1/μ²).
[[nodiscard]] std::vector<double> low_frequency_grid(const LowFrequencySystem& system, double mu_max, int uniform = 600,
                                                     double duration = 0);

/// μ0 = 2π (8 + 1/4)/T [rad/s]: where excursion_variance stops resolving cos μT (cos μ0T = 0).
[[nodiscard]] double excursion_switch_frequency(double duration);

/// Variance of the excursion x(t + T) − x(t) of a low-frequency response over the duration T [s]
/// from its one-sided spectrum S_x(μ) on the sorted grid `mu` [unit²]:
///   σ_T² = ∫ S_x(μ) 2 (1 − cos μT) dμ.
/// For a DOF without restoring S_x ~ S_F(0)/(B² μ²) as μ → 0: x is not stationary (a random walk,
/// its own variance infinite) but its excursion in the duration is finite when there is damping.
/// Trapezoidal rule on the grid up to μ0 = excursion_switch_frequency(T) (the integrand at μ = 0,
/// V(0) T² with V = μ² S_x the velocity spectrum, from the first grid point), the mean 2 S_x of the
/// oscillating factor above it, plus 2 S_x(μ0)/T, the leading term of −∫_μ0^∞ 2 S_x cos μT dμ by
/// parts (sin μ0T = 1). For a damped free mass under white noise S0 it gives
/// (S0/B²)[πT − (πM/B)(1 − e^{−BT/M})] (tests).
[[nodiscard]] double excursion_variance(const std::vector<double>& mu, const std::vector<double>& spectrum, double duration);

/// S_c(μ) = cᵀ H(μ) S_F(μ) H(μ)ᴴ c for each combination c (rows of `combinations`, 6 real
/// coefficients: a DOF, a point's displacement component, a tether's tension sensitivity),
/// H = [C − μ² M + iμ B]⁻¹, for the drift load spectrum `drift_load(μ)` and the gust load `wind_load(μ)`.
using LoadSpectrum = std::function<Mat6(double mu)>;
[[nodiscard]] LowFrequencyResponse low_frequency_response(const LowFrequencySystem& system,
                                                          const std::vector<Eigen::Matrix<double, 1, 6>>& combinations,
                                                          const std::vector<double>& mu, const LoadSpectrum& drift_load,
                                                          const LoadSpectrum& wind_load);

}  // namespace tethys::motion
