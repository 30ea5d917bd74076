// Mean drift: the far-field formula against the short-wave limit of a vertical cylinder; far field
// and near field (pressure integration) against the exact linear (MacCamy & Fuchs) result of a
// bottom-mounted cylinder; far field against near field for a fixed truncated cylinder, a freely
// floating hemisphere and (yaw) a box in oblique waves; yaw zero on axisymmetric bodies.
#include "bem/drift.hpp"
#include "bem/free_floating.hpp"
#include "bem/mean_drift.hpp"
#include "bem/near_field_drift.hpp"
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

// Near field (pressure integration) on the same bottom-mounted cylinder as above: within 2% of the
// exact linear result (the target). The quadratic velocity and waterline terms nearly
// cancel, so the near field needs the finer vertical panelling near z = 0 more than the far field.
TEST(MeanDrift, NearFieldBottomMountedCylinderMatchesMacCamyFuchs) {
  const double a = 1.0, h = 3.0;
  const PanelMesh mesh = make_vertical_cylinder(a, h, 48, 24, 0, false);
  bem::Environment env;
  env.depth = h;
  bem::BemSolver solver(mesh, env);
  const bem::SurfaceGradient gradient(mesh);
  for (double ka : {0.8, 1.5}) {
    const double k = ka / a, omega = std::sqrt(env.g * k * std::tanh(k * h));
    const bem::FrequencyResult r = solver.solve(omega, {0.0});
    const std::vector<bem::Vec6> d = bem::near_field_mean_drift(mesh, gradient, r, env, {0.0}, Vec3::Zero());
    const double cg_over_c = 0.5 * (1 + 2 * k * h / std::sinh(2 * k * h));
    const double exact = exact_cylinder_drift(env.rho, env.g, k, a, cg_over_c);
    std::printf("k a %.1f: near-field drift BEM %.5g N/m^2, MacCamy-Fuchs %.5g (%.2f%%)\n", ka, d[0](0), exact,
                100 * (d[0](0) / exact - 1));
    EXPECT_NEAR(d[0](0) / exact, 1.0, 0.02);
    EXPECT_LT(std::abs(d[0](1)), 1e-3 * std::abs(exact));
    EXPECT_LT(std::abs(d[0](5)), 1e-3 * std::abs(exact) * a);
  }
}

// Prints and compares far field and near field for surge, sway and yaw.
void expect_far_equals_near(const char* what, const bem::Vec6& far, const bem::Vec6& near, double tolerance,
                            double force_scale, double moment_scale) {
  std::printf("%s: far field surge %.5g sway %.5g yaw %.5g; near field %.5g %.5g %.5g\n", what, far(0), far(1), far(5),
              near(0), near(1), near(5));
  EXPECT_NEAR(near(0), far(0), tolerance * force_scale) << what << " surge";
  EXPECT_NEAR(near(1), far(1), tolerance * force_scale) << what << " sway";
  EXPECT_NEAR(near(5), far(5), tolerance * moment_scale) << what << " yaw";
}

// Truncated cylinder a = 1, draft 1, deep water, held fixed, k a = 1: the two methods agree
// within 3% (the target) and yaw is zero on the axisymmetric body.
TEST(MeanDrift, FixedTruncatedCylinderFarFieldEqualsNearField) {
  const double a = 1.0;
  const PanelMesh mesh = make_vertical_cylinder(a, 1.0, 40, 12, 6, true);
  bem::Environment env;
  bem::BemSolver solver(mesh, env);
  const bem::SurfaceGradient gradient(mesh);
  const double omega = std::sqrt(env.g * 1.0 / a);
  bem::FrequencyResult r = solver.solve(omega, {0.0, 45.0});
  bem::add_mean_drift(r, mesh, gradient, env, {0.0, 45.0}, Vec3::Zero());
  for (std::size_t b = 0; b < 2; ++b) {
    const double scale = r.drift_momentum.fixed[b].head<2>().norm();
    expect_far_equals_near(b == 0 ? "fixed cylinder, 0 deg" : "fixed cylinder, 45 deg", r.drift_momentum.fixed[b],
                           r.drift_pressure.fixed[b], 0.03, scale, scale * a);
    // Axisymmetric: no yaw moment (both methods; 1e-3 of F a: the rounding of the sums).
    EXPECT_LT(std::abs(r.drift_momentum.fixed[b](5)), 1e-3 * scale * a);
    EXPECT_LT(std::abs(r.drift_pressure.fixed[b](5)), 1e-3 * scale * a);
  }
}

// Freely floating hemisphere a = 1 (mass ρV, CoG 0.3 a below the waterline, radii of gyration
// 0.35 a), deep water, K a = 0.6 and 1.2: far field = near field within 3% (the target).
TEST(MeanDrift, FloatingHemisphereFarFieldEqualsNearField) {
  const double a = 1.0;
  const PanelMesh mesh = make_floating_hemisphere(a, 14, 40);
  bem::Environment env;
  bem::BemSolver solver(mesh, env);
  const bem::SurfaceGradient gradient(mesh);
  const bem::EquilibriumBody body =
      bem::equilibrium_body(solver.hydrostatics().volume, Vec3(0, 0, -0.3 * a), Vec3::Constant(0.35 * a), Vec3::Zero(), env);
  const bem::Mat6 stiffness = solver.hydrostatics().stiffness + body.gravity_stiffness;
  for (double Ka : {0.6, 1.2}) {
    const double omega = std::sqrt(env.g * Ka / a);
    bem::FrequencyResult r = solver.solve(omega, {30.0});
    const std::vector<bem::Vec6c> motions = bem::free_floating_motions(r, body.mass_matrix, stiffness);
    bem::add_mean_drift(r, mesh, gradient, env, {30.0}, Vec3::Zero(), motions);
    const double scale = r.drift_momentum.floating[0].head<2>().norm();
    char what[64];
    std::snprintf(what, sizeof what, "floating hemisphere K a %.1f", Ka);
    expect_far_equals_near(what, r.drift_momentum.floating[0], r.drift_pressure.floating[0], 0.03, scale, scale * a);
    std::snprintf(what, sizeof what, "fixed hemisphere K a %.1f", Ka);
    expect_far_equals_near(what, r.drift_momentum.fixed[0], r.drift_pressure.fixed[0], 0.03,
                           r.drift_momentum.fixed[0].head<2>().norm(), scale * a);
  }
}

// A box 4 × 2 m, draft 1 m (936 panels), in waves 30° off its long axis has a yaw drift moment:
// far field (Newman's formula) and near field agree within 3% of |F| and of the moment scale
// |F| × 2 m, fixed and freely floating (measured: fixed surge 0.1%, sway 1.0%, yaw 0.8% of the
// scale; the near field converges slowly at the box's sharp edges: 416 panels give 1.5%, 2.7%).
TEST(MeanDrift, BoxYawMomentFarFieldEqualsNearField) {
  const PanelMesh mesh = make_box(4.0, 2.0, 1.0, 24, 12, 9);
  bem::Environment env;
  bem::BemSolver solver(mesh, env);
  const bem::SurfaceGradient gradient(mesh);
  const double omega = std::sqrt(env.g * 1.2);
  bem::FrequencyResult r = solver.solve(omega, {30.0});
  const bem::EquilibriumBody body =
      bem::equilibrium_body(solver.hydrostatics().volume, Vec3(0, 0, -0.4), Vec3(0.7, 1.2, 1.25), Vec3::Zero(), env);
  const std::vector<bem::Vec6c> motions =
      bem::free_floating_motions(r, body.mass_matrix, solver.hydrostatics().stiffness + body.gravity_stiffness);
  bem::add_mean_drift(r, mesh, gradient, env, {30.0}, Vec3::Zero(), motions);
  const double scale = r.drift_momentum.fixed[0].head<2>().norm();
  EXPECT_GT(std::abs(r.drift_momentum.fixed[0](5)), 0.05 * scale * 2.0);  // a real yaw moment
  expect_far_equals_near("fixed box, 30 deg", r.drift_momentum.fixed[0], r.drift_pressure.fixed[0], 0.03, scale, scale * 2.0);
  expect_far_equals_near("floating box, 30 deg", r.drift_momentum.floating[0], r.drift_pressure.floating[0], 0.03,
                         r.drift_momentum.floating[0].head<2>().norm(), r.drift_momentum.floating[0].head<2>().norm() * 2.0);
}

}  // namespace
