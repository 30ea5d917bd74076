// Far-field mean drift: the formula against the short-wave limit of a vertical cylinder, and the
// BEM against the exact linear (MacCamy & Fuchs) far field of a bottom-mounted cylinder.
#include "bem/drift.hpp"
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

namespace {

using namespace tethys;
using cdouble = std::complex<double>;
constexpr double pi = std::numbers::pi;

// Exact drift on a vertical cylinder (radius a) from the MacCamy–Fuchs far field,
// a(θ) = √(2/(πk)) e^{iπ/4} Σ ε_n c_n cos nθ, c_n = −J_n'(ka)/H_n^(2)'(ka), put in
// F̄_x = ½ ρ g (c_g/c) ∫ |a|² (1 − cos θ) dθ, the formula of drift.hpp at β = 0.
double exact_cylinder_drift(double rho, double g, double k, double a, double cg_over_c) {
  const int modes = static_cast<int>(k * a) + 30;
  std::vector<cdouble> c(modes);
  for (int n = 0; n < modes; ++n) {
    const double x = k * a;
    const double jp = n == 0 ? -std::cyl_bessel_j(1, x) : 0.5 * (std::cyl_bessel_j(n - 1, x) - std::cyl_bessel_j(n + 1, x));
    const double yp = n == 0 ? -std::cyl_neumann(1, x) : 0.5 * (std::cyl_neumann(n - 1, x) - std::cyl_neumann(n + 1, x));
    c[n] = -jp / cdouble(jp, -yp);
  }
  const int nt = 4096;
  double sum = 0;
  for (int t = 0; t < nt; ++t) {
    const double th = 2 * pi * t / nt;
    cdouble s = 0;
    for (int n = 0; n < modes; ++n) s += (n == 0 ? 1.0 : 2.0) * c[n] * std::cos(n * th);
    sum += std::norm(std::sqrt(2 / (pi * k)) * s) * (1 - std::cos(th));
  }
  return 0.5 * rho * g * cg_over_c * sum * 2 * pi / nt;
}

// Geometric optics: short waves reflect off the lit half of the cylinder like off a wall, giving
// F̄_x → (2/3) ρ g A² a (e.g. Faltinsen 1990 §5.1). At k a = 40 the formula is within 2% of it.
TEST(MeanDrift, FormulaReachesTheShortWaveLimit) {
  const double ratio = exact_cylinder_drift(1025, 9.81, 40.0, 1.0, 0.5) / (1025 * 9.81 * 1.0);
  std::printf("vertical cylinder k a = 40: drift / (rho g A^2 a) = %.4f (short-wave limit 2/3)\n", ratio);
  EXPECT_NEAR(ratio, 2.0 / 3.0, 0.02 * 2.0 / 3.0);
}

// Bottom-mounted cylinder a = 1, h = 3, 48 × 24 panels at k a = 0.8 and 1.5: BEM far-field drift
// within 2% of the exact linear result (the target; measured −0.3% and −0.6%; with 12
// panels down the height −0.7% and −2.0%: the vertical resolution near z = 0 decides); no sway drift.
TEST(MeanDrift, BottomMountedCylinderMatchesMacCamyFuchs) {
  const double a = 1.0, h = 3.0;
  const PanelMesh mesh = make_vertical_cylinder(a, h, 48, 24, 0, false);
  bem::Environment env;
  env.depth = h;
  bem::BemSolver solver(mesh, env);
  for (double ka : {0.8, 1.5}) {
    const double k = ka / a, omega = std::sqrt(env.g * k * std::tanh(k * h));
    const bem::FrequencyResult r = solver.solve(omega, {0.0});
    const bem::MeanDrift d = bem::far_field_mean_drift(mesh, r, env, {0.0}, Vec3::Zero());
    const double cg_over_c = 0.5 * (1 + 2 * k * h / std::sinh(2 * k * h));
    const double exact = exact_cylinder_drift(env.rho, env.g, k, a, cg_over_c);
    std::printf("k a %.1f: drift BEM %.5g N/m^2, MacCamy-Fuchs %.5g (%.2f%%)\n", ka, d.surge[0], exact, 100 * (d.surge[0] / exact - 1));
    EXPECT_NEAR(d.surge[0] / exact, 1.0, 0.02);
    EXPECT_LT(std::abs(d.sway[0]), 1e-3 * std::abs(exact));
  }
}

}  // namespace
