// Response statistics: a linear oscillator under white noise against σ² = π S0/(2 k c); the
// Rayleigh most probable maximum against the exact mode of the largest of N Rayleigh peaks;
// spectral moments and Tz of a closed-form spectrum; the response spectrum of a linear
// combination over spread headings; the WF + LF combination rule.
#include "motion/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

namespace {

using namespace tethys::motion;
constexpr double pi = std::numbers::pi;

TEST(MotionStatistics, LinearOscillatorUnderWhiteNoiseMatchesTheClosedForm) {
  // m ẍ + c ẋ + k x = F, one-sided S_F = S0: σ_x² = ∫ S0/|k − mω² + icω|² dω = π S0/(2 k c)
  // (= π S0/(4 ζ ωn³ m²)).
  const double m = 2e6, k = 8e6, zeta = 0.04, s0 = 3e10;
  const double wn = std::sqrt(k / m), c = 2 * zeta * wn * m;
  std::vector<double> omega, s;
  const double top = 40 * wn;
  for (int i = 1; i <= 400000; ++i) {
    const double w = top * i / 400000.0;  // Δω = 1e-4 rad/s: 400 points across the 2ζωn half-power band
    omega.push_back(w);
    s.push_back(s0 / std::norm(std::complex<double>(k - m * w * w, c * w)));
  }
  const SpectralStatistics r = spectral_statistics(omega, s, 10800);
  // The part beyond `top`, ∫ S0/(m² ω⁴) = S0/(3 m² top³), is added to the grid's.
  const double expected = pi * s0 / (2 * k * c) - s0 / (3 * m * m * std::pow(top, 3));
  EXPECT_NEAR(r.m0 / expected, 1.0, 1e-5);  // trapezoidal error at this Δω
  // Its Tz is 2π/ωn to O(ζ) (m2 = π S0/(2 c m)): exactly 2π √(m0/m2) of the same integrals.
  EXPECT_NEAR(r.tz, 2 * pi / wn, 0.02 * 2 * pi / wn);
  EXPECT_NEAR(r.mpm, r.sigma * std::sqrt(2 * std::log(10800 / r.tz)), 1e-12 * r.mpm);
}

TEST(MotionStatistics, RayleighMostProbableMaximumIsTheModeOfTheLargestPeak) {
  // The largest of N Rayleigh peaks has density N f F^(N−1); its mode tends to σ √(2 ln N) with a
  // relative excess O(1/(2 ln N)²). Found here by a fine scan of the density.
  for (double n : {100.0, 1000.0, 10000.0}) {
    const double sigma = 2.5;
    double best = 0, best_density = -1;
    for (int i = 1; i < 200000; ++i) {
      const double x = 8 * sigma * i / 200000.0;
      const double f = x / (sigma * sigma) * std::exp(-x * x / (2 * sigma * sigma));
      const double cdf = 1 - std::exp(-x * x / (2 * sigma * sigma));
      const double density = n * f * std::pow(cdf, n - 1);
      if (density > best_density) best_density = density, best = x;
    }
    const double mpm = rayleigh_mpm(sigma, n);
    EXPECT_DOUBLE_EQ(mpm, sigma * std::sqrt(2 * std::log(n)));
    EXPECT_NEAR(mpm / best, 1.0, 1.5 / std::pow(2 * std::log(n), 2)) << "N " << n;  // the asymptotic excess
  }
}

TEST(MotionStatistics, MomentsOfThePiersonMoskowitzSpectrum) {
  // PM: m_n ∝ ωpⁿ 1.25^(n/4) Γ(1 − n/4), so m0 = Hs²/16 and Tz/Tp = (√1.25 √π)^(−1/2) = 0.7104
  // (DNV-RP-C205 §3.5.5: 0.7117 from its cubic fit at γ = 1).
  const double hs = 5, tp = 12;
  std::vector<double> omega, s;
  for (int i = 1; i <= 200000; ++i) {
    omega.push_back(i * 2e-4);
    s.push_back(pierson_moskowitz(omega.back(), hs, tp));
  }
  const SpectralStatistics r = spectral_statistics(omega, s, 10800);
  EXPECT_NEAR(r.m0 / (hs * hs / 16), 1.0, 1e-5);
  // 2e-4: m2's ω⁻³ tail beyond 40 rad/s is 2e-4 of it, half that on Tz.
  EXPECT_NEAR(r.tz / tp, 1 / std::sqrt(std::sqrt(1.25 * pi)), 2e-4);
  EXPECT_NEAR(r.sigma, hs / 4, 1e-5 * hs);
}

TEST(MotionStatistics, ResponseSpectrumOfALinearCombinationOverSpreadHeadings) {
  ResponseTable t;
  t.response = {"a", "b"};
  t.unit = {"m/m", "m/m"};
  t.omega = {0.5, 1.0};
  t.heading_deg = {-10, 10};
  using C = std::complex<double>;
  t.value = {{{C(1, 0), C(0, 2)}, {C(2, 1), C(1, 1)}}, {{C(0, 1), C(3, 0)}, {C(1, -1), C(0, 0)}}};
  const std::vector<double> w{0.25, 0.75};
  const std::vector<C> c{C(2, 0), C(0, -1)};
  const WaveSpectrum s = [](double omega) { return omega * omega; };
  const std::vector<double> r = response_spectrum(t, w, c, s);
  for (std::size_t k = 0; k < 2; ++k) {
    double expected = 0;
    for (std::size_t h = 0; h < 2; ++h) expected += w[h] * std::norm(c[0] * t.value[h][k][0] + c[1] * t.value[h][k][1]);
    expected *= t.omega[k] * t.omega[k];
    EXPECT_NEAR(r[k], expected, 1e-12 * expected);
  }
  const std::vector<double> one = response_spectrum(t, w, 1, s);
  EXPECT_NEAR(one[0], (0.25 * 4 + 0.75 * 9) * 0.25, 1e-12);
}

TEST(MotionStatistics, CombinationAndLowFrequencyRules) {
  // DNV-OS-E301: max(LF_max + 2σ_WF, WF_max + 2σ_LF).
  EXPECT_DOUBLE_EQ(combined_extreme(4.0, 1.0, 10.0, 3.0), 12.0);
  EXPECT_DOUBLE_EQ(combined_extreme(9.0, 2.5, 3.0, 1.0), 11.0);
  SpectralStatistics narrow;
  narrow.sigma = 1, narrow.cycles = 100, narrow.bandwidth = 0;
  double w = -1;
  EXPECT_DOUBLE_EQ(low_frequency_mpm(narrow, 0.6, &w), rayleigh_mpm(1, 100));  // narrow band: Rayleigh
  EXPECT_EQ(w, 0.0);
  SpectralStatistics broad = narrow;
  broad.bandwidth = 0.6;
  EXPECT_DOUBLE_EQ(low_frequency_mpm(broad, 0.6, &w), exponential_mpm(1, 100));  // quasi-static: exponential
  EXPECT_DOUBLE_EQ(exponential_mpm(1, 100), std::log(100.0) - 1);
}

}  // namespace
