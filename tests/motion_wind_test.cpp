// Wind: the gust spectra against their closed-form variances (API RP 2A: σ_u²; Davenport: 6 κ U10²;
// Harris and NPD/Frøya: Beta-function integrals), the mean profiles at their reference heights,
// and the wind load's aerodynamic damping against a finite difference of the quadratic drag law.
#include "motion/wind.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using namespace tethys::motion;
constexpr double pi = std::numbers::pi;

/// ∫ S(f) df over f in [1e-9, 1e9] Hz by the trapezoidal rule in ln f (S f is smooth in ln f);
/// 400,000 points: relative error below 1e-8, tails beyond the ends below 1e-5 for these spectra.
double gust_variance(const GustSpectrum& g, const WindProfile& p, double z) {
  const double a = std::log(1e-9), b = std::log(1e9);
  const int n = 400000;
  const double h = (b - a) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double f = std::exp(a + i * h);
    sum += (i == 0 || i == n ? 0.5 : 1.0) * gust_spectrum_hz(g, p, f, z) * f;
  }
  return sum * h;
}

WindProfile npd(double u0) {
  WindProfile p;
  p.kind = WindProfileKind::npd;
  p.reference_speed = u0;
  return p;
}

TEST(MotionWind, GustSpectraHaveTheirClosedFormVariances) {
  const WindProfile p = npd(35.0);
  const double u10 = mean_wind_speed(p, 10.0);
  EXPECT_DOUBLE_EQ(u10, 35.0);
  GustSpectrum g;
  g.surface_drag_coefficient = 0.002;

  g.kind = GustSpectrumKind::davenport;  // f S/(κU²) = 4x²/(1+x²)^(4/3): ∫ = 4κU² × 3/2
  EXPECT_NEAR(gust_variance(g, p, 10.0) / (6 * 0.002 * u10 * u10), 1.0, 1e-4);  // the ln f tails (x^(−2/3) decay)

  g.kind = GustSpectrumKind::harris;  // ∫ (2+x²)^(−5/6) dx = 2^(−1/3) √π Γ(1/3)/(2 Γ(5/6))
  const double harris = 4 * 0.002 * u10 * u10 * std::pow(2.0, -1.0 / 3.0) * std::sqrt(pi) * std::tgamma(1.0 / 3.0) /
                        (2 * std::tgamma(5.0 / 6.0));
  EXPECT_NEAR(gust_variance(g, p, 10.0) / harris, 1.0, 1e-4);

  for (double z : {10.0, 40.0}) {
    g.kind = GustSpectrumKind::api;  // σ²/f_p (1 + 1.5 f/f_p)^(−5/3) integrates to σ² = (I(z) U(z))²
    const double sigma = api_turbulence_intensity(z) * mean_wind_speed(p, z);
    EXPECT_NEAR(gust_variance(g, p, z) / (sigma * sigma), 1.0, 1e-4) << "z " << z;

    g.kind = GustSpectrumKind::npd;  // ∫ (1 + (a f)^n)^(−p) df = Γ(1/n) Γ(p − 1/n)/(a n Γ(p)), p = 5/(3n)
    const double n = 0.468, pe = 5 / (3 * n);
    const double a = 172 * std::pow(z / 10, 2.0 / 3.0) * std::pow(35.0 / 10, -0.75);
    const double npd_variance = 320 * std::pow(3.5, 2) * std::pow(z / 10, 0.45) * std::tgamma(1 / n) * std::tgamma(pe - 1 / n) /
                                (a * n * std::tgamma(pe));
    EXPECT_NEAR(gust_variance(g, p, z) / npd_variance, 1.0, 1e-4) << "z " << z;
  }
  // Per rad/s it is the same variance.
  g.kind = GustSpectrumKind::api;
  EXPECT_NEAR(gust_spectrum(g, p, 2 * pi * 0.01, 20.0) * 2 * pi, gust_spectrum_hz(g, p, 0.01, 20.0), 1e-12);
}

TEST(MotionWind, ProfilesPassThroughTheirReference) {
  WindProfile p;
  p.reference_speed = 30;
  p.reference_height = 10;
  p.kind = WindProfileKind::power;
  EXPECT_NEAR(mean_wind_speed(p, 10), 30, 1e-12);
  EXPECT_NEAR(mean_wind_speed(p, 40), 30 * std::pow(4.0, 0.12), 1e-12);
  p.kind = WindProfileKind::logarithmic;
  EXPECT_NEAR(mean_wind_speed(p, 10), 30, 1e-12);
  EXPECT_NEAR(mean_wind_speed(p, 100), 30 * std::log(1e6) / std::log(1e5), 1e-12);
  // ISO 19901-1 eq. A.7-1 at 100 m for U0 = 30 m/s: 30 (1 + 0.0573 √5.5 ln 10) = 39.28 m/s.
  EXPECT_NEAR(mean_wind_speed(npd(30), 100), 30 * (1 + 0.0573 * std::sqrt(5.5) * std::log(10.0)), 1e-12);
  EXPECT_NEAR(mean_wind_speed(npd(30), 100), 39.28, 0.01);
}

TEST(MotionWind, AerodynamicDampingIsTheDerivativeOfTheQuadraticLoad) {
  WindModel w;
  w.profile = npd(25);
  w.direction_deg = 30;
  w.areas = {{"deck", 2000, 1.1, Vec3(5, -3, 30)}, {"columns", 800, 0.6, Vec3(0, 0, 12)}};
  const Vec3 ref(0, 0, 0);
  const Vec6 mean = mean_wind_load(w, ref);
  // ½ ρ Cs A U² along the wind, summed: the force's direction is the wind's.
  EXPECT_NEAR(std::atan2(mean(1), mean(0)) * 180 / pi, 30, 1e-9);
  const Mat6 b = aerodynamic_damping(w, ref);
  // Load on the body moving with velocity v (6 DOF): Σ ½ρ Cs A |U e − u|(U e − u), u = J(r) v.
  auto load = [&](const Vec6& v) {
    Vec6 q = Vec6::Zero();
    const Vec3 e(std::cos(pi / 6), std::sin(pi / 6), 0);
    for (const WindArea& a : w.areas) {
      const Vec3 r = a.centre - ref;
      const Vec3 u = v.head<3>() + v.tail<3>().cross(r);
      Vec3 rel = mean_wind_speed(w.profile, a.centre.z()) * e - u;
      rel.z() = 0;  // the wind load is horizontal
      const Vec3 f = 0.5 * w.air_density * a.shape_coefficient * a.area * rel.norm() * rel;
      q.head<3>() += f;
      q.tail<3>() += r.cross(f);
    }
    return q;
  };
  for (int j = 0; j < 6; ++j) {
    Vec6 dv = Vec6::Zero();
    dv(j) = 1e-4;
    const Vec6 fd = -(load(dv) - load(-dv)) / 2e-4;
    for (int i = 0; i < 6; ++i) {
      // Central differences of a smooth function: O(h²) ~ 1e-8 relative.
      EXPECT_NEAR(b(i, j), fd(i), 1e-6 * (1 + b.cwiseAbs().maxCoeff())) << i << "," << j;
    }
  }
  // Gust load of one area along x: (ρ Cs A U)² S_u.
  WindModel one;
  one.profile = npd(25);
  one.gust.kind = GustSpectrumKind::npd;
  one.areas = {{"deck", 1000, 1.0, Vec3(0, 0, 10)}};
  const double gain = one.air_density * 1000 * 25;
  const double expected = gain * gain * gust_spectrum(one.gust, one.profile, 0.05, 10);
  EXPECT_NEAR(wind_force_spectrum(one, ref, 0.05)(0, 0), expected, 1e-12 * expected);  // the same product: round-off
}

}  // namespace
