// Slow drift: Newman's force spectrum against the closed form for a box spectrum and a constant
// drift coefficient, and against the full difference-frequency double sum over wave components
// (QTF T_ij = ½(D_i + D_j), which Newman's T at the mean frequency equals exactly for a linear D);
// the drift coefficients read from a HydroDatabase; Aranha's damping for a linear D; the
// low-frequency response of a lightly damped oscillator under white noise.
#include "mesher/errors.hpp"
#include "motion/slow_drift.hpp"
#include "motion/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <complex>
#include <numbers>

namespace {

using namespace tethys::motion;
constexpr double pi = std::numbers::pi;

Vec6 surge(double d) {
  Vec6 v = Vec6::Zero();
  v(0) = d;
  return v;
}

TEST(MotionSlowDrift, NewmanSpectrumOfABoxSpectrumIsATriangle) {
  // S = S0 on [a, b], D constant: S_F(μ) = 8 S0² D² (b − a − μ) for 0 ≤ μ < b − a.
  const double a = 0.4, b = 0.9, s0 = 2.0, d = 3e4;
  const WaveSpectrum box = [&](double w) { return (w >= a - 1e-12 && w <= b + 1e-12) ? s0 : 0.0; };
  const DriftFunction drift = [&](double) { return surge(d); };
  for (double mu : {0.0, 0.05, 0.2, 0.45}) {
    const Mat6 s = newman_force_spectrum(drift, box, a, b, mu);
    // The integrand is constant on the range: the trapezoidal rule is exact up to round-off.
    EXPECT_NEAR(s(0, 0), 8 * s0 * s0 * d * d * (b - a - mu), 1e-9 * 8 * s0 * s0 * d * d) << "mu " << mu;
    EXPECT_EQ(s(1, 1), 0.0);
  }
  EXPECT_EQ(newman_force_spectrum(drift, box, a, b, 0.6)(0, 0), 0.0);
}

TEST(MotionSlowDrift, NewmanSpectrumEqualsTheFullDifferenceFrequencySum) {
  // Wave components ω_i = ω0 + iΔω with amplitudes a_i² = 2 S(ω_i) Δω; the slowly varying force
  // Σ_i Σ_j a_i a_j T_ij cos((ω_i − ω_j)t + φ_i − φ_j) has, at μ_m = mΔω, the spectral density
  // 8 Σ_i S_i S_{i+m} T²_{i,i+m} Δω and the variance 2 Σ_{i<j} a_i² a_j² T_ij².
  // A band-limited sea, S0 sin⁴ on [0.3, 1.5] rad/s: zero with its derivatives at both ends, so the
  // trapezoidal end weights of Newman's integral meet zeros and it equals the components' sum.
  const double lo = 0.3, hi = 1.5;
  const WaveSpectrum s = [&](double w) { return (w > lo && w < hi) ? 2.0 * std::pow(std::sin(pi * (w - lo) / (hi - lo)), 4) : 0.0; };
  const DriftFunction drift = [](double w) { return surge(1e4 + 5e4 * w); };  // linear: Newman is exact
  const double w0 = lo, dw = 0.002;
  const int n = 601;  // ω_i from 0.3 to 1.5 rad/s
  std::vector<double> w(n), sw(n);
  for (int i = 0; i < n; ++i) w[i] = w0 + i * dw, sw[i] = s(w[i]);
  auto qtf = [&](int i, int j) { return 0.5 * (drift(w[i])(0) + drift(w[j])(0)); };
  double variance_sum = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const double t = qtf(i, j);
      variance_sum += 2 * (2 * sw[i] * dw) * (2 * sw[j] * dw) * t * t;
    }
  }
  double variance_newman = 0;
  for (int m = 1; m < n; ++m) {
    double density = 0;
    for (int i = 0; i + m < n; ++i) density += 8 * sw[i] * sw[i + m] * std::pow(qtf(i, i + m), 2) * dw;
    // Newman's integral on the same points (its trapezoidal end weights fall on S = 0).
    const Mat6 newman = newman_force_spectrum(drift, s, w.front(), w.back(), m * dw, n - m);
    if (m % 50 == 1) {
      EXPECT_NEAR(newman(0, 0), density, 1e-8 * density) << "mu " << m * dw;
    }
    variance_newman += density * dw;
  }
  EXPECT_NEAR(variance_newman / variance_sum, 1.0, 1e-10);  // the same sum, rearranged
}

TEST(MotionSlowDrift, DriftCoefficientsFromTheDatabaseAndAranhaDamping) {
  tethys::bem::HydroDatabase db;
  db.heading_deg = {0.0, 90.0};
  const double c = 2e5;  // D_x = c ω at 0°, D_y = c ω at 90°: linear, so interpolation is exact
  for (double w = 0.2; w < 2.01; w += 0.1) {
    tethys::bem::FrequencyResult f;
    f.omega = w;
    Vec6 d0 = Vec6::Zero(), d90 = Vec6::Zero();
    d0(0) = c * w, d90(1) = c * w;
    f.drift_momentum.floating = {d0, d90};
    db.frequencies.push_back(f);
  }
  const DriftCoefficients drift(db);
  EXPECT_EQ(drift.source(), "momentum (floating)");
  EXPECT_NEAR(drift.at(0.55, 0)(0), c * 0.55, 1e-6);
  EXPECT_NEAR(drift.at(0.1, 0)(0), c * 0.1, 1e-6);  // linearly to zero below the first frequency
  EXPECT_NEAR(drift.at(0.55, 45)(0), 0.5 * c * 0.55, 1e-6);  // halfway between the headings
  EXPECT_NEAR(drift.derivative(0.55, 0)(0), c, 1e-6);
  EXPECT_THROW((void)drift.at(0.5, 120.0), tethys::InputError);

  // Aranha, head sea: B11 = 2 ∫ S (ω/g)(ω c + 4 c ω) dω = (10 c/g) m2; the heading terms
  // (ω/g) 2 ∂D_i/∂β cos β with ∂D_x/∂β = −2cω/π and ∂D_y/∂β = 2cω/π per rad (one-sided at the edge
  // 0° of the solved span 0–90°): B12 = −(8c/πg) m2, B22 = (8c/πg) m2.
  const WaveSpectrum s = make_wave_spectrum(SpectrumKind::jonswap, 5.0, 9.0, 3.3);
  std::vector<double> grid;
  for (int i = 0; i <= 1800; ++i) grid.push_back(0.2 + i * 0.001);
  const std::vector<double> tw = trapezoid_weights(grid);
  double m2 = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) m2 += tw[k] * grid[k] * grid[k] * s(grid[k]);
  const Mat6 b = wave_drift_damping(drift, {{0.0, 1.0}}, s, grid, 9.80665);
  EXPECT_NEAR(b(0, 0), 10 * c / 9.80665 * m2, 1e-9 * b(0, 0));  // the same trapezoidal sums
  EXPECT_NEAR(b(0, 1), -8 * c / (pi * 9.80665) * m2, 1e-9 * b(0, 0));
  EXPECT_NEAR(b(1, 1), 8 * c / (pi * 9.80665) * m2, 1e-9 * b(0, 0));
  EXPECT_EQ(b(5, 5), 0.0);
  // Mean drift 2 ∫ S D dω = 2 c m1.
  double m1 = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) m1 += tw[k] * grid[k] * s(grid[k]);
  EXPECT_NEAR(mean_drift_load(drift, {{0.0, 1.0}}, s, grid)(0), 2 * c * m1, 1e-9 * c * m1);

  // No drift in the database: empty, zero everywhere.
  tethys::bem::HydroDatabase none = db;
  for (auto& f : none.frequencies) f.drift_momentum.floating.clear();
  EXPECT_TRUE(DriftCoefficients(none).empty());
  EXPECT_EQ(DriftCoefficients(none).source(), "none");
}

TEST(MotionSlowDrift, LowFrequencyResponseOfALightlyDampedOscillator) {
  // Surge alone (the other DOF stiff and uncoupled) under a white-noise load S0: σ² = π S0/(2 k c)
  // less the part above μ_max, S0/(3 m² μ_max³). The grid clusters points at the resonance.
  LowFrequencySystem sys;
  const double m = 5e7, k = 2e5 * 10, zeta = 0.02;
  const double wn = std::sqrt(k / m);
  sys.mass = Mat6::Identity() * 1e9;
  sys.stiffness = Mat6::Identity() * 1e12;
  sys.damping = Mat6::Identity() * 1e9;
  sys.mass(0, 0) = m, sys.stiffness(0, 0) = k, sys.damping(0, 0) = 2 * zeta * wn * m;
  const double s0 = 4e9, mu_max = 20 * wn;
  const std::vector<double> mu = low_frequency_grid(sys, mu_max);
  Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
  row(0) = 1;
  const LowFrequencyResponse r = low_frequency_response(
      sys, {row}, mu, [&](double) { Mat6 s = Mat6::Zero(); s(0, 0) = s0; return s; }, [](double) { return Mat6::Zero(); });
  const SpectralStatistics st = spectral_statistics(mu, r.total[0], 10800);
  const double expected = pi * s0 / (2 * k * sys.damping(0, 0)) - s0 / (3 * m * m * std::pow(mu_max, 3));
  // 1e-3: the trapezoidal rule on the clustered grid (relative steps 1e-4 … 0.5 around ωn).
  EXPECT_NEAR(st.m0 / expected, 1.0, 1e-3);
  EXPECT_NEAR(st.tz, 2 * pi / wn, 0.1 * 2 * pi / wn);  // Tz of a white-noise-driven oscillator → 2π/ωn as ζ → 0
  EXPECT_LT(st.bandwidth, 0.5);                         // narrow-banded: Rayleigh side of the rule
  EXPECT_EQ(r.drift[0], r.total[0]);
  EXPECT_NEAR(r.quasi_static[0][10], s0 / (k * k), 1e-12 * s0 / (k * k));
}

TEST(MotionSlowDrift, ExcursionOfADampedFreeMassUnderWhiteNoiseMatchesTheClosedForm) {
  // Surge without restoring, M ẍ + B ẋ = F, one-sided S_F = S0: x is a random walk, but its
  // excursion in T has σ_T² = ∫ S0 2(1 − cos μT)/(μ²(μ²M² + B²)) dμ
  //   = (S0/B²)[πT − (πM/B)(1 − e^{−BT/M})]
  // (partial fractions; ∫ 2(1 − cos μT)/μ² = πT, ∫ cos μT/(μ²M² + B²) = π e^{−BT/M}/(2MB)), less the
  // part above μ_max, ≈ 2 S0/(3 M² μ_max³). Diffusive (T = 108 M/B) and ballistic-to-diffusive (T = 3.6 M/B).
  const double duration = 10800, b = 1e6, s0 = 1e10, mu_max = 2.0;
  for (const double m : {1e8, 3e9}) {
    LowFrequencySystem sys;
    sys.mass = Mat6::Identity() * 1e9;
    sys.stiffness = Mat6::Identity() * 1e12;
    sys.damping = Mat6::Identity() * 1e9;
    sys.mass(0, 0) = m, sys.stiffness(0, 0) = 0, sys.damping(0, 0) = b;
    EXPECT_TRUE(unrestrained_dofs(sys)[0]);
    EXPECT_FALSE(unrestrained_dofs(sys)[2]);
    const std::vector<double> mu = low_frequency_grid(sys, mu_max, 600, duration);
    Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
    row(0) = 1;
    const LowFrequencyResponse r = low_frequency_response(
        sys, {row}, mu, [&](double) { Mat6 s = Mat6::Zero(); s(0, 0) = s0; return s; }, [](double) { return Mat6::Zero(); });
    const double variance = excursion_variance(mu, r.total[0], duration);
    const double expected = s0 / (b * b) * (pi * duration - pi * m / b * (1 - std::exp(-b * duration / m))) -
                            2 * s0 / (3 * m * m * std::pow(mu_max, 3));
    std::printf("M/B = %.0f s: excursion sigma %.6g m, closed form %.6g m\n", m / b, std::sqrt(variance), std::sqrt(expected));
    // 1e-3: the trapezoidal rule (24 points per period of cos μT, then geometric steps of 2%).
    EXPECT_NEAR(variance / expected, 1.0, 1e-3) << "M = " << m;
  }
  // A restrained oscillator's excursion over a long T is that of two independent samples: 2σ².
  LowFrequencySystem sys;
  sys.mass = Mat6::Identity() * 1e9;
  sys.stiffness = Mat6::Identity() * 1e12;
  sys.damping = Mat6::Identity() * 1e9;
  const double m = 5e7, k = 2e6, c = 2 * 0.05 * std::sqrt(k / m) * m;
  sys.mass(0, 0) = m, sys.stiffness(0, 0) = k, sys.damping(0, 0) = c;
  std::vector<double> mu = low_frequency_grid(sys, 2.0);
  const std::vector<double> fine = low_frequency_grid(LowFrequencySystem{sys.mass, sys.damping, Mat6::Zero()}, 2.0, 600, duration);
  mu.insert(mu.end(), fine.begin(), fine.end());
  std::sort(mu.begin(), mu.end());
  mu.erase(std::unique(mu.begin(), mu.end()), mu.end());
  Eigen::Matrix<double, 1, 6> row = Eigen::Matrix<double, 1, 6>::Zero();
  row(0) = 1;
  const LowFrequencyResponse r = low_frequency_response(
      sys, {row}, mu, [&](double) { Mat6 s = Mat6::Zero(); s(0, 0) = s0; return s; }, [](double) { return Mat6::Zero(); });
  const double sigma2 = spectral_statistics(mu, r.total[0], duration).m0;
  EXPECT_NEAR(excursion_variance(mu, r.total[0], duration) / (2 * sigma2), 1.0, 2e-3);
}

}  // namespace
