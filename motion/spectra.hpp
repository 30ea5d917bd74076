// Wave spectra of a sea state: Pierson–Moskowitz and JONSWAP, one-sided, in ω
// (DNV-RP-C205 §3.5.5; docs/motion_theory.md §8), and spectral moments of a response.
#pragma once

#include <functional>
#include <vector>

namespace tethys::motion {

/// One-sided wave spectrum S(ω) [m² s/rad] with ∫ S dω = Hs²/16.
using WaveSpectrum = std::function<double(double omega)>;

/// Pierson–Moskowitz: S = (5/16) Hs² ωp⁴ ω⁻⁵ exp(−(5/4)(ω/ωp)⁻⁴), ωp = 2π/Tp [m, s].
[[nodiscard]] double pierson_moskowitz(double omega, double hs, double tp);

/// JONSWAP: A_γ S_PM γ^exp(−(ω−ωp)²/(2σ²ωp²)), σ = 0.07 (ω ≤ ωp) or 0.09, A_γ = 1 − 0.287 ln γ.
[[nodiscard]] double jonswap(double omega, double hs, double tp, double gamma = 3.3);

[[nodiscard]] WaveSpectrum make_pierson_moskowitz(double hs, double tp);
[[nodiscard]] WaveSpectrum make_jonswap(double hs, double tp, double gamma = 3.3);

/// Trapezoidal weights of a sorted frequency grid (∫ f dω ≈ Σ w_k f(ω_k)).
[[nodiscard]] std::vector<double> trapezoid_weights(const std::vector<double>& omega);

/// n-th spectral moment m_n = ∫ ωⁿ |H(ω)|² S(ω) dω on the grid, by the trapezoidal rule.
[[nodiscard]] double spectral_moment(const std::vector<double>& omega, const std::vector<double>& response_squared,
                                     const WaveSpectrum& spectrum, int n);

}  // namespace tethys::motion
