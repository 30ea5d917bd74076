// Sea states: every wave spectrum integrates to Hs²/16 (Pierson–Moskowitz, JONSWAP with DNV's
// closed-form and with the exact normaliser, the two-peak Torsethaugen), cos^2s spreading weights
// sum to 1 and give the closed-form mean of cos², and a scatter diagram whose probabilities do not
// sum to 1 is refused naming its source.
#include "mesher/errors.hpp"
#include "motion/sea_state.hpp"
#include "motion/spectra.hpp"
#include "motion/spreading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace tethys::motion;
constexpr double pi = std::numbers::pi;

/// ∫ S dω by the trapezoidal rule on [0.01, 60] rad/s with Δω = 2e-4: far finer than any peak
/// (γ's σ ωp ≥ 0.07 × 0.2 rad/s); the ω⁻⁵ tail beyond 60 rad/s is 1.25 (ωp/60)⁴ ≤ 2e-7 of Hs²/16.
double variance(const WaveSpectrum& s) {
  const double a = 0.01, b = 60.0;
  const int n = 299950;
  const double h = (b - a) / n;
  double sum = 0.5 * (s(a) + s(b));
  for (int i = 1; i < n; ++i) sum += s(a + i * h);
  return sum * h;
}

TEST(MotionSpectra, PiersonMoskowitzAndJonswapIntegrateToHsSquaredOver16) {
  for (double tp : {6.0, 10.0, 16.0}) {
    const double hs = 7.0, m0 = hs * hs / 16;
    // 0.5%: the acceptance; the quadrature above is good to 1e-6.
    EXPECT_NEAR(variance(make_pierson_moskowitz(hs, tp)) / m0, 1.0, 5e-3) << "PM Tp " << tp;
    // DNV's A_γ = 1 − 0.287 ln γ is an approximation: within 0.5% for 1 ≤ γ ≤ 5 (0.25% at 3.3).
    for (double gamma : {1.0, 2.0, 3.3, 5.0}) {
      EXPECT_NEAR(variance(make_jonswap(hs, tp, gamma)) / m0, 1.0, 5e-3) << "JONSWAP γ " << gamma << " Tp " << tp;
    }
    // The normalised JONSWAP is exact for any γ (1e-5: the normaliser's Simpson rule and this quadrature).
    for (double gamma : {1.0, 3.3, 7.0, 10.0, 20.0}) {
      EXPECT_NEAR(variance(make_wave_spectrum(SpectrumKind::jonswap, hs, tp, gamma)) / m0, 1.0, 1e-5)
          << "normalised JONSWAP γ " << gamma << " Tp " << tp;
    }
  }
}

TEST(MotionSpectra, TorsethaugenIntegratesToHsSquaredOver16AndHasTwoPeaks) {
  struct Case {
    double hs, tp;
  };
  // Wind-dominated (Tp ≤ 6.6 Hs^(1/3)) and swell-dominated seas, from a short wind sea to a long swell.
  for (const Case c : {Case{2, 5}, Case{4, 7}, Case{8, 10}, Case{15, 14}, Case{2, 14}, Case{4, 18}, Case{10, 20}}) {
    const double m0 = c.hs * c.hs / 16;
    const TorsethaugenPeaks p = torsethaugen_peaks(c.hs, c.tp);
    EXPECT_EQ(p.wind_dominated, c.tp <= 6.6 * std::cbrt(c.hs)) << c.hs << " " << c.tp;
    EXPECT_NEAR(p.h1 * p.h1 + p.h2 * p.h2, c.hs * c.hs, 1e-9 * c.hs * c.hs);  // the peaks share the energy
    // 0.5%: the acceptance (Torsethaugen too); with the exact A_γ it is met to quadrature error.
    EXPECT_NEAR(variance(make_wave_spectrum(SpectrumKind::torsethaugen, c.hs, c.tp)) / m0, 1.0, 5e-3)
        << "Hs " << c.hs << " Tp " << c.tp;
    // The single-point function agrees with the precomputed one.
    const WaveSpectrum s = make_wave_spectrum(SpectrumKind::torsethaugen, c.hs, c.tp);
    EXPECT_NEAR(torsethaugen(2 * pi / c.tp, c.hs, c.tp), s(2 * pi / c.tp), 1e-12 * s(2 * pi / c.tp));
  }
  // Swell-dominated Hs 4 m, Tp 18 s: a swell peak at 18 s and a wind-sea peak at 6.6 H2^(1/3).
  const TorsethaugenPeaks p = torsethaugen_peaks(4, 18);
  const WaveSpectrum s = make_wave_spectrum(SpectrumKind::torsethaugen, 4, 18);
  const double w1 = 2 * pi / p.tp1, w2 = 2 * pi / p.tp2, mid = 0.5 * (w1 + w2);
  EXPECT_GT(s(w1), s(mid));
  EXPECT_GT(s(w2), s(mid)) << "no secondary peak at " << p.tp2 << " s";
}

TEST(MotionSpreading, Cos2sWeightsSumToOneAndGiveTheMeanOfCosSquared) {
  for (double s : {1.0, 2.0, 4.0, 10.0, 50.0}) {
    // ∫ D dθ = 1 over ±90° (K(s) = Γ(s+1)/(√π Γ(s+½))), Simpson with 20,000 intervals: 1e-10.
    double integral = 0;
    const int n = 20000;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      integral += w * cos2s_spreading(-pi / 2 + pi * i / n, s);
    }
    integral *= pi / n / 3;
    EXPECT_NEAR(integral, 1.0, 1e-10) << "s " << s;
    const std::vector<SpreadHeading> h = spread_headings(30.0, s, 45);
    double sum = 0, mean_cos2 = 0, first_moment = 0;
    for (const SpreadHeading& x : h) {
      sum += x.weight;
      const double d = (x.heading_deg - 30.0) * pi / 180;
      mean_cos2 += x.weight * std::cos(d) * std::cos(d);
      first_moment += x.weight * d;
    }
    EXPECT_NEAR(sum, 1.0, 1e-12) << "s " << s;  // the weights are normalised: round-off
    EXPECT_NEAR(first_moment, 0.0, 1e-12);       // symmetric about the mean heading
    // E[cos²] = ∫cos^(2s+2)/∫cos^(2s) = (2s+1)/(2s+2); 2e-3: cos² taken at the centres of 4° bins.
    EXPECT_NEAR(mean_cos2, (2 * s + 1) / (2 * s + 2), 2e-3) << "s " << s;
  }
  const std::vector<SpreadHeading> one = spread_headings(10.0, std::numeric_limits<double>::infinity(), 9);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].heading_deg, 10.0);
  EXPECT_EQ(one[0].weight, 1.0);
}

TEST(MotionScatter, ProbabilitiesMustSumToOne) {
  ScatterDiagram d;
  d.source = "site_scatter.csv";
  d.hs = {1, 3, 5};
  d.tp = {6, 8, 10};
  d.probability = {{0.1, 0.2, 0.0}, {0.1, 0.3, 0.1}, {0.0, 0.1, 0.1}};
  const std::vector<SeaState> states = sea_states(d);
  EXPECT_EQ(states.size(), 7u);  // the cells with a probability > 0
  double sum = 0;
  for (const SeaState& s : states) sum += s.probability;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_EQ(states.front().name, "hs1_tp6");

  d.probability[1][1] = 0.2;  // now 0.9
  try {
    check_scatter_diagram(d);
    FAIL() << "a scatter diagram summing to 0.9 was accepted";
  } catch (const tethys::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("site_scatter.csv"), std::string::npos) << what;
    EXPECT_NE(what.find("0.9"), std::string::npos) << what;
  }
  d.probability[1][1] = 0.3 + 5e-7;  // within 1e-6: accepted
  EXPECT_NO_THROW(check_scatter_diagram(d));
  d.probability[1][1] = 0.3 + 2e-6;
  EXPECT_THROW(check_scatter_diagram(d), tethys::InputError);
  d.probability[1][1] = 0.3;
  d.probability[2].pop_back();
  EXPECT_THROW(check_scatter_diagram(d), tethys::InputError);
}

}  // namespace
