// Short-term statistics of a Gaussian response from its spectrum: spectral moments, σ, mean
// zero-crossing period, the Rayleigh most probable maximum in a duration; the low-frequency extreme
// between Rayleigh and exponential; and the combination of wave-frequency and low-frequency
// extremes (docs/motion_theory.md §15).
#pragma once

#include "motion/spectra.hpp"
#include "motion/transfer_functions.hpp"

#include <complex>
#include <vector>

namespace tethys::motion {

/// Statistics of a zero-mean response with one-sided spectrum S_r(ω).
struct SpectralStatistics {
  double m0{0}, m1{0}, m2{0};  ///< spectral moments ∫ ωⁿ S_r dω [unit², unit² rad/s, unit² rad²/s²]
  double sigma{0};             ///< √m0 [unit]
  double tz{0};                ///< mean zero-up-crossing period 2π √(m0/m2) [s] (0 when m0 = 0)
  double cycles{0};            ///< N = duration/Tz
  double mpm{0};               ///< most probable maximum in the duration, Rayleigh: σ √(2 ln N) [unit]
  double bandwidth{0};         ///< Vanmarcke's q = √(1 − m1²/(m0 m2)) [-] (0: narrow band)
};

/// Most probable largest of N Rayleigh-distributed peaks of a Gaussian process of standard
/// deviation σ: σ √(2 ln N) (Longuet-Higgins 1952; Ochi 1973), σ for N ≤ e^½ (a single cycle).
[[nodiscard]] double rayleigh_mpm(double sigma, double cycles);

/// Most probable largest of N samples of an exponentially distributed process of standard
/// deviation σ whose mean lies σ above its floor (the slowly varying drift force of a narrow-band
/// sea, |A(t)|² with A Rayleigh): P(X − X̄ > x) = e^(−1 − x/σ), so x_N = σ (ln N − 1), never below 0.
[[nodiscard]] double exponential_mpm(double sigma, double cycles);

/// Moments (trapezoidal rule on the sorted grid `omega`), σ, Tz and the Rayleigh MPM in
/// `duration` [s] of the response spectrum `response_spectrum` [unit² s/rad] sampled on `omega`.
[[nodiscard]] SpectralStatistics spectral_statistics(const std::vector<double>& omega,
                                                     const std::vector<double>& response_spectrum, double duration);

/// Response spectrum S_r(ω_k) = Σ_h w_h |Σ_r c_r H_r(ω_k, β_h)|² S(ω_k) of the linear combination
/// with coefficients c (one per response of `table`, zero for those not in it) of the responses of
/// a ResponseTable, for a sea whose energy comes from the table's headings with weights w (one per
/// heading, summing to 1; the long-crested sea has one). Throws std::invalid_argument on size mismatches.
[[nodiscard]] std::vector<double> response_spectrum(const ResponseTable& table, const std::vector<double>& heading_weight,
                                                    const std::vector<std::complex<double>>& coefficients,
                                                    const WaveSpectrum& spectrum);
/// The same for one response of the table (c = unit vector).
[[nodiscard]] std::vector<double> response_spectrum(const ResponseTable& table, const std::vector<double>& heading_weight,
                                                    std::size_t response, const WaveSpectrum& spectrum);

/// Most probable maximum of a low-frequency (slow-drift) response between the Rayleigh and the
/// exponential limit (docs/motion_theory.md §15.2): weight w = clamp(q/q_qs, 0, 1) on the
/// exponential, q the bandwidth of the response spectrum and q_qs that of its quasi-static part
/// (the force spectrum through the static stiffness alone). A lightly damped resonant response is
/// narrow-banded (q → 0): the sum of many force contributions, Gaussian, Rayleigh peaks (Næss 1986);
/// a quasi-static one follows the force, whose distribution is exponential (Stansberg 1991).
/// Returns the MPM [unit]; `weight` (if not null) receives w.
[[nodiscard]] double low_frequency_mpm(const SpectralStatistics& response, double quasi_static_bandwidth,
                                       double* weight = nullptr);

/// Combined extreme of a wave-frequency (WF) and a low-frequency (LF) dynamic response, DNV-OS-E301
/// Ch.2 Sec.2 (offset and line tension): max(x_LF,max + x_WF,sig, x_WF,max + x_LF,sig), x_sig = 2σ.
[[nodiscard]] double combined_extreme(double wf_mpm, double wf_sigma, double lf_mpm, double lf_sigma);

}  // namespace tethys::motion
