// Checks of the free-surface Green function's wave part against slow, independent evaluations of
// its defining wavenumber integrals, against the eigenfunction series, and against the boundary
// conditions it must satisfy.
#include "bem/green_function.hpp"
#include "bem/special_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <ostream>
#include <algorithm>
#include <vector>

namespace {

using namespace tethys::bem;
constexpr double pi = std::numbers::pi;

// Composite 10-point Gauss–Legendre over [a, b] with `panels` panels (long double accumulation).
long double integrate(const std::function<long double(long double)>& f, long double a, long double b,
                      int panels) {
  static const double x[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244,
                              0.8650633666889845, 0.9739065285171717};
  static const double w[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820,
                              0.1494513491505806, 0.0666713443086881};
  long double sum = 0;
  const long double d = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const long double mid = a + (p + 0.5L) * d;
    for (int k = 0; k < 5; ++k) {
      sum += w[k] * 0.5L * d * (f(mid - 0.5L * d * x[k]) + f(mid + 0.5L * d * x[k]));
    }
  }
  return sum;
}

// PV ∫_0^∞ g(u)/(u − 1) du for smooth g decaying like e^{−uY}: subtract g(1) on [0, 2].
long double principal_value(const std::function<long double(long double)>& g, double Y, double X) {
  const long double g1 = g(1.0L);
  const double umax = 2.0 + 42.0 / Y;
  const int panels_near = 4000;
  const int panels_far = static_cast<int>(std::max(2000.0, (umax - 2.0) * std::max(1.0, X) * 8.0));
  const long double near = integrate([&](long double u) { return (g(u) - g1) / (u - 1.0L); }, 0.0L, 2.0L, panels_near);
  const long double far = integrate([&](long double u) { return g(u) / (u - 1.0L); }, 2.0L, umax, panels_far);
  return near + far;
}

struct Point {
  double X, Y;
};
void PrintTo(const Point& p, std::ostream* os) { *os << "(X " << p.X << ", Y " << p.Y << ")"; }

class DeepWaterIntegralTest : public ::testing::TestWithParam<Point> {};

// The kernel's f, ∂f/∂X, ∂f/∂Y against direct quadrature of their wavenumber integrals:
// 1e-6 relative (the accuracy target), relative to max(|f|, 1/r) for the derivatives
// whose own value can pass through zero.
TEST_P(DeepWaterIntegralTest, MatchesDirectQuadrature) {
  const auto [X, Y] = GetParam();
  const DeepWaterIntegral d = deep_water_integral(X, Y);
  const long double f = principal_value([&](long double u) { return std::exp(-u * Y) * std::cyl_bessel_j(0.0L, u * X); }, Y, X);
  const long double fX = principal_value([&](long double u) { return -u * std::exp(-u * Y) * std::cyl_bessel_j(1.0L, u * X); }, Y, X);
  const long double fY = principal_value([&](long double u) { return -u * std::exp(-u * Y) * std::cyl_bessel_j(0.0L, u * X); }, Y, X);
  const double scale = std::max(std::abs(static_cast<double>(f)), 1.0 / std::hypot(X, Y));
  EXPECT_NEAR(d.f, static_cast<double>(f), 1e-6 * std::abs(static_cast<double>(f)) + 1e-9 * scale) << "X=" << X << " Y=" << Y;
  EXPECT_NEAR(d.f_X, static_cast<double>(fX), 1e-6 * scale) << "X=" << X << " Y=" << Y;
  EXPECT_NEAR(d.f_Y, static_cast<double>(fY), 1e-6 * scale) << "X=" << X << " Y=" << Y;
}

INSTANTIATE_TEST_SUITE_P(Grid, DeepWaterIntegralTest,
                         ::testing::Values(Point{0.0, 0.3}, Point{1e-5, 0.5}, Point{0.01, 0.05}, Point{0.01, 2.0},
                                           Point{0.1, 0.1}, Point{0.3, 1.0}, Point{1.0, 0.05}, Point{1.0, 1.0},
                                           Point{2.5, 0.4}, Point{3.0, 5.0}, Point{6.0, 0.2}, Point{10.0, 1.0},
                                           Point{11.9, 0.3}, Point{12.1, 0.3}, Point{20.0, 3.0}, Point{40.0, 0.1},
                                           Point{0.5, 15.0}, Point{5.0, 30.0}, Point{0.05, 45.0}),
                         [](const ::testing::TestParamInfo<Point>& info) { return "point" + std::to_string(info.index); });

// Struve functions against their integral representation H_n(x) = (2(x/2)^n / (√π Γ(n+1/2)))
// ∫_0^{π/2} sin(x cos θ) sin^{2n} θ dθ (A&S 12.1.7), on both sides of the series/asymptotic switch.
TEST(GreenSpecialFunctions, StruveAgainstIntegral) {
  for (double x : {0.01, 0.5, 1.0, 3.0, 7.5, 11.99, 12.01, 15.0, 25.0, 60.0}) {
    const long double h0 = 2.0L / pi * integrate([&](long double t) { return std::sin(x * std::cos(t)); }, 0.0L, pi / 2, 400);
    const long double h1 = 2.0L * x / pi * integrate([&](long double t) { return std::sin(x * std::cos(t)) * std::sin(t) * std::sin(t); }, 0.0L, pi / 2, 400);
    EXPECT_NEAR(struve_h0(x), static_cast<double>(h0), 1e-12 * std::max(1.0, std::abs(static_cast<double>(h0)))) << x;
    EXPECT_NEAR(struve_h1(x), static_cast<double>(h1), 1e-12 * std::max(1.0, std::abs(static_cast<double>(h1)))) << x;
  }
}

// Deep water: the full G = 1/r + 1/r' + G_wave satisfies ∂G/∂z = K G on z = 0, is symmetric in
// field and source, and radiates: for KR ≫ 1, G_wave → −2πiK e^{K(z+ζ)} H0^(2)(KR) (e^{iωt}).
TEST(GreenDeepWater, FreeSurfaceConditionSymmetryAndFarField) {
  const double K = 0.8;
  const auto green = make_deep_water_green(K);
  for (double R : {0.3, 2.0, 7.0}) {
    const double zeta = -0.7;
    const WavePart w = green->evaluate(R, 0.0, zeta);
    const double r = std::hypot(R, zeta);
    const std::complex<double> G = 2.0 / r + w.value;   // 1/r + 1/r' at z = 0
    const std::complex<double> dGdz = w.d_dz;            // ∂(1/r + 1/r')/∂z = 0 at z = 0
    EXPECT_LT(std::abs(dGdz - K * G), 1e-8 * std::abs(K * G)) << R;
    const WavePart a = green->evaluate(R, -0.2, -1.1), b = green->evaluate(R, -1.1, -0.2);
    EXPECT_LT(std::abs(a.value - b.value), 1e-14 * std::abs(a.value));
  }
  const double R = 400.0 / K, z = -0.3, zeta = -0.5;
  const WavePart w = green->evaluate(R, z, zeta);
  const double x = K * R;
  const std::complex<double> far = -2.0 * pi * std::complex<double>(0, 1) * K * std::exp(K * (z + zeta)) *
                                   std::complex<double>(bessel_j0(x), -bessel_y0(x));
  // Next term of the asymptotics is the non-oscillating −2K/(KR)-like part: O(1/(KR)) relative to 1/√(KR).
  EXPECT_LT(std::abs(w.value - far), 0.06 * std::abs(far));
}

// Finite depth, the defining integral (John 1950) evaluated slowly in long double:
// G − 1/r − 1/r'' = 2 PV∫ (k+K) e^{−kh} cosh k(z+h) cosh k(ζ+h)/(k sinh kh − K cosh kh) J0(kR) dk − iπ Res.
std::complex<double> john_integral(double K, double h, double R, double z, double zeta) {
  const double k0 = wavenumber_from_deep(K, h);
  auto P = [&](long double k) {
    return 2.0L * (k + K) * std::exp(-k * h) * std::cosh(k * (z + h)) * std::cosh(k * (zeta + h)) /
           (k * std::sinh(k * h) - K * std::cosh(k * h)) * std::cyl_bessel_j(0.0L, k * R);
  };
  auto F = [&](long double k) { return (k - k0) * P(k); };  // smooth through k0
  const long double delta = 1e-6L * k0;
  const long double residue = 0.5L * (F(k0 + delta) + F(k0 - delta));
  const long double near = integrate([&](long double k) { return (F(k) - residue) / (k - k0); }, 0.0L, 2.0L * k0, 4000);
  const double kmax = 2.0 * k0 + 44.0 / std::abs(z + zeta);
  const long double far = integrate(P, 2.0L * k0, kmax, static_cast<int>(std::max(4000.0, kmax * std::max(R, h) * 4)));
  return {static_cast<double>(near + far), static_cast<double>(-pi * residue)};
}

struct DepthCase {
  double K, h, R, z, zeta;
};
void PrintTo(const DepthCase& c, std::ostream* os) {
  *os << "(K " << c.K << ", h " << c.h << ", R " << c.R << ", z " << c.z << ", zeta " << c.zeta << ")";
}
class FiniteDepthGreenTest : public ::testing::TestWithParam<DepthCase> {};

// Wave part + 1/r' against the slow John integral: 1e-6 relative to |G|.
TEST_P(FiniteDepthGreenTest, MatchesJohnIntegral) {
  const auto c = GetParam();
  const auto green = make_finite_depth_green_exact(c.K, c.h);
  const WavePart w = green->evaluate(c.R, c.z, c.zeta);
  const std::complex<double> reference = john_integral(c.K, c.h, c.R, c.z, c.zeta);
  const std::complex<double> ours = w.value + 1.0 / std::hypot(c.R, c.z + c.zeta);
  const double scale = std::abs(reference) + 1.0 / std::hypot(c.R, c.z - c.zeta);
  EXPECT_LT(std::abs(ours - reference), 1e-6 * scale) << "ours " << ours << " reference " << reference;
}

INSTANTIATE_TEST_SUITE_P(Cases, FiniteDepthGreenTest,
                         ::testing::Values(DepthCase{1.0, 2.0, 0.3, -0.4, -0.6}, DepthCase{1.0, 2.0, 0.9, -1.9, -1.8},
                                           DepthCase{0.2, 3.0, 0.0, -0.5, -1.0}, DepthCase{0.05, 10.0, 2.0, -1.0, -8.0},
                                           DepthCase{2.0, 5.0, 1.0, -0.2, -0.3}, DepthCase{1.0, 2.0, 1.5, -0.5, -1.2},
                                           DepthCase{1.0, 2.0, 4.0, -1.0, -1.5}, DepthCase{0.5, 30.0, 5.0, -1.0, -2.0}),
                         [](const ::testing::TestParamInfo<DepthCase>& info) { return "case" + std::to_string(info.index); });

// The integral form (R < h/2) and the eigenfunction series (R >= h/2) meet continuously, with
// derivatives; and the boundary conditions hold: ∂G/∂z = K G at z = 0, ∂G/∂z = 0 at z = −h.
TEST(GreenFiniteDepth, SeriesMeetsIntegralAndBoundaryConditions) {
  const double K = 0.7, h = 4.0;
  const auto green = make_finite_depth_green_exact(K, h);
  const double Rs = 0.5 * h;
  const WavePart a = green->evaluate(Rs * (1 - 1e-9), -1.0, -2.5), b = green->evaluate(Rs, -1.0, -2.5);
  EXPECT_LT(std::abs(a.value - b.value), 1e-7 * std::abs(b.value));
  EXPECT_LT(std::abs(a.d_dR - b.d_dR), 1e-6 * std::abs(b.d_dR));
  EXPECT_LT(std::abs(a.d_dz - b.d_dz), 1e-6 * std::abs(b.d_dz));
  EXPECT_LT(std::abs(a.d_dzeta - b.d_dzeta), 1e-6 * std::abs(b.d_dzeta));
  for (double R : {0.4, 1.5, 3.0, 8.0}) {
    for (double zeta : {-0.5, -3.5}) {
      // Free surface.
      WavePart w = green->evaluate(R, 0.0, zeta);
      double r = std::hypot(R, zeta), r2 = std::hypot(R, zeta + 2 * h);
      std::complex<double> G = 2.0 / r + 1.0 / r2 + w.value;
      std::complex<double> dGdz = w.d_dz - (zeta + 2 * h) / (r2 * r2 * r2);
      EXPECT_LT(std::abs(dGdz - K * G), 1e-6 * std::abs(K * G)) << "R " << R << " zeta " << zeta;
      // Sea bed.
      w = green->evaluate(R, -h, zeta);
      const double rp = std::hypot(R, zeta - h);
      dGdz = w.d_dz + (h - zeta) / (rp * rp * rp);
      EXPECT_LT(std::abs(dGdz), 1e-6 * std::abs(w.value + 3.0 / rp)) << "R " << R << " zeta " << zeta;
      // Reciprocity.
      const WavePart p = green->evaluate(R, -1.2, zeta), q = green->evaluate(R, zeta, -1.2);
      EXPECT_LT(std::abs(p.value - q.value), 1e-9 * std::abs(p.value));
      EXPECT_LT(std::abs(p.d_dz - q.d_dzeta), 1e-8 * std::abs(p.d_dz));
    }
  }
}

// Deep-water limit. The sea bed changes G by algebraically small amounts (the Rankine-like part of
// the deep-water G violates ∂G/∂z = 0 at z = −h by O(1/(K h³))), not e^{−2kh}: measured 2.7e-6 at
// K h = 40; at K h = 400 the two functions agree to 1e-6 relative.
TEST(GreenFiniteDepth, DeepWaterLimit) {
  const double K = 1.0, h = 400.0;
  const auto finite = make_finite_depth_green_exact(K, h);
  const auto deep = make_deep_water_green(K);
  for (double R : {0.2, 1.0, 3.0, 15.0, 30.0}) {
    const double z = -0.4, zeta = -1.3;
    const WavePart f = finite->evaluate(R, z, zeta), d = deep->evaluate(R, z, zeta);
    const std::complex<double> Gf = f.value + 1.0 / std::hypot(R, z + zeta + 2 * h);
    EXPECT_LT(std::abs(Gf - d.value), 1e-6 * (std::abs(d.value) + 1.0 / std::hypot(R, z - zeta))) << R;
    EXPECT_LT(std::abs(f.d_dR - d.d_dR), 2e-6 * std::abs(d.d_dR) + 1e-6 / (R * R + 1)) << R;
  }
}

}  // namespace

namespace {

// The tabulated deep-water kernel against the direct evaluation on a dense sweep of every region
// (polar table near r = 0, Cartesian table, far-field series, and their borders): 1e-6 of
// max(|f|, 1/r) — the accuracy target for the wave part.
TEST(DeepWaterTable, MatchesDirectEvaluationEverywhere) {
  double worst = 0, worst_x = 0, worst_y = 0;
  for (double X : {0.0, 1e-5, 3e-4, 0.01, 0.07, 0.3, 0.9, 1.41, 1.99, 2.01, 3.3, 7.77, 12.5, 19.9, 22.6, 31.9, 32.1, 45.0, 120.0}) {
    for (double Y : {1e-4, 2e-3, 0.02, 0.11, 0.5, 1.0, 1.41, 2.2, 4.4, 9.3, 17.0, 22.6, 31.0, 33.0, 50.0}) {
      const DeepWaterIntegral e = deep_water_integral(X, Y), t = deep_water_integral_fast(X, Y);
      const double scale = std::max(std::abs(e.f), 1.0 / std::hypot(X, Y));
      const double err = std::max({std::abs(e.f - t.f), std::abs(e.f_X - t.f_X), std::abs(e.f_Y - t.f_Y)}) / scale;
      if (err > worst) worst = err, worst_x = X, worst_y = Y;
    }
  }
  std::printf("tabulated deep-water kernel: worst relative error %.2e at X = %g, Y = %g\n", worst, worst_x, worst_y);
  EXPECT_LT(worst, 1e-6);
}

}  // namespace

namespace {

// The solver's (tabulated) kernel against the exact one, value and gradient, real and imaginary.
TEST(DeepWaterTable, KernelMatchesExactKernel) {
  const double K = 0.7;
  const auto fast = make_deep_water_green(K), exact = make_deep_water_green_exact(K);
  double worst = 0;
  for (double R : {0.0, 0.01, 0.4, 2.5, 9.0, 30.0, 80.0}) {
    for (double z : {-0.01, -0.3, -2.0, -15.0}) {
      const WavePart a = fast->evaluate(R, z, -0.2), b = exact->evaluate(R, z, -0.2);
      const double scale = std::abs(b.value) + 2 * K / (K * std::hypot(R, z - 0.2));
      const double gscale = std::abs(b.d_dz) + std::abs(b.d_dR) + 2 * K * K / std::pow(K * std::hypot(R, z - 0.2), 2);
      worst = std::max({worst, std::abs(a.value - b.value) / scale, std::abs(a.d_dR - b.d_dR) / gscale,
                        std::abs(a.d_dz - b.d_dz) / gscale});
    }
  }
  EXPECT_LT(worst, 1e-6);
}

}  // namespace

namespace {

// The per-frequency finite-depth tables against the exact kernel over the extent they cover,
// including points on the free surface, near the sea bed and across R = h/2 where the exact
// kernel switches from the integral to the series: 1e-6 of |G| (value) and of the gradient scale.
TEST(FiniteDepthTable, MatchesExactKernel) {
  for (const auto& [K, h] : {std::pair{1.0, 3.0}, std::pair{0.05, 40.0}, std::pair{0.3, 12.0}}) {
    GreenExtent extent{2.5 * h, -h};
    const auto fast = make_finite_depth_green(K, h, extent);
    const auto exact = make_finite_depth_green_exact(K, h);
    double worst = 0;
    for (double R : {0.0, 0.013 * h, 0.21 * h, 0.4999 * h, 0.5001 * h, 0.9 * h, 2.3 * h}) {
      for (double z : {0.0, -0.11 * h, -0.5 * h, -0.97 * h}) {
        for (double zeta : {-0.03 * h, -0.4 * h, -0.999 * h}) {
          const WavePart a = fast->evaluate(R, z, zeta), b = exact->evaluate(R, z, zeta);
          const double r = std::hypot(R, z - zeta);
          const double scale = std::abs(b.value) + 1.0 / r;
          const double gscale = std::abs(b.d_dR) + std::abs(b.d_dz) + 1.0 / (r * r);
          worst = std::max({worst, std::abs(a.value - b.value) / scale, std::abs(a.d_dR - b.d_dR) / gscale,
                            std::abs(a.d_dz - b.d_dz) / gscale, std::abs(a.d_dzeta - b.d_dzeta) / gscale});
        }
      }
    }
    std::printf("finite-depth table K %.2f h %.1f: worst relative error %.2e\n", K, h, worst);
    EXPECT_LT(worst, 1e-6) << "K " << K << " h " << h;
  }
}

}  // namespace

namespace {

// The batch forms the assembly calls (deep_water_integral_many and the kernels' evaluate_soa)
// against the single-point forms, over every region of the deep-water table (polar near r = 0,
// Cartesian, far series, the exact core r < 1e-4) in one shuffled batch longer than a chunk, so
// that neighbouring points take different regions. They use the same nodes and weights and differ
// only by the last bits of ln r (glibc's vector log, 4 ulp): 1e-12 relative to max(|f|, 1/r).
TEST(DeepWaterTable, BatchMatchesSinglePoint) {
  std::vector<double> X, Y;
  for (double x : {0.0, 2e-5, 0.01, 0.3, 1.41, 1.999, 2.001, 7.77, 19.9, 23.99, 24.01, 45.0}) {
    for (double y : {0.0, 3e-5, 0.02, 0.5, 1.99, 2.2, 9.3, 23.0, 31.0}) {
      if (x == 0 && y == 0) continue;  // the log singularity itself
      X.push_back(x), Y.push_back(y);
    }
  }
  // A fixed shuffle (no two neighbours from the same row of the sweep).
  for (std::size_t i = 0; i < X.size(); ++i) {
    const std::size_t j = (i * 37 + 11) % X.size();
    std::swap(X[i], X[j]), std::swap(Y[i], Y[j]);
  }
  const std::size_t n = X.size();
  ASSERT_GT(n, 64u);
  std::vector<double> f(n), fx(n), ej0(n), ej1(n);
  deep_water_integral_many(n, X.data(), Y.data(), f.data(), fx.data(), ej0.data(), ej1.data());
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const DeepWaterIntegral t = deep_water_integral_fast(X[i], Y[i]);
    const double scale = std::max(std::abs(t.f), 1.0 / std::hypot(X[i], Y[i]));
    worst = std::max({worst, std::abs(f[i] - t.f) / scale, std::abs(fx[i] - t.f_X) / scale});
    const double decay = std::exp(-Y[i]);
    // e^{−Y}J0, e^{−Y}J1: the tables' (or, in the far region, the direct) values, within 1e-6.
    EXPECT_NEAR(ej0[i], decay * bessel_j0(X[i]), 1e-6) << X[i] << " " << Y[i];
    EXPECT_NEAR(ej1[i], decay * bessel_j1(X[i]), 1e-6) << X[i] << " " << Y[i];
  }
  std::printf("deep-water batch against single points: worst relative difference %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);

  // The kernels' structure-of-arrays batch: the deep-water table's own, and the default
  // (evaluate_many transposed) of the finite-depth table.
  const double K = 0.6, h = 4.0;
  const auto deep = make_deep_water_green(K);
  const auto finite = make_finite_depth_green(K, h, GreenExtent{30.0, -h});
  std::vector<double> R, z, zeta;
  for (std::size_t i = 0; i < n; ++i) {
    R.push_back(std::min(X[i] / K, 29.0));
    const double depth = std::min(Y[i] / K, 1.9 * h);  // z + ζ within the fluid
    z.push_back(-0.3 * depth), zeta.push_back(-0.7 * depth);
  }
  for (const WaveGreenFunction* g : {deep.get(), finite.get()}) {
    std::vector<std::vector<double>> rows(8, std::vector<double>(n));
    double* const out[8] = {rows[0].data(), rows[1].data(), rows[2].data(), rows[3].data(),
                            rows[4].data(), rows[5].data(), rows[6].data(), rows[7].data()};
    g->evaluate_soa(n, R.data(), z.data(), zeta.data(), out);
    double worst_soa = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const WavePart w = g->evaluate(R[i], z[i], zeta[i]);
      const std::complex<double> single[4] = {w.value, w.d_dR, w.d_dz, w.d_dzeta};
      const double scale = std::abs(w.value) + std::abs(w.d_dR) + std::abs(w.d_dz) + K / (K * std::hypot(R[i], z[i] + zeta[i]));
      for (int c = 0; c < 4; ++c) {
        worst_soa = std::max(worst_soa, std::abs(std::complex<double>(out[2 * c][i], out[2 * c + 1][i]) - single[c]) / scale);
      }
    }
    EXPECT_LT(worst_soa, 1e-12) << (g == deep.get() ? "deep water" : "finite depth");
  }
}

}  // namespace
