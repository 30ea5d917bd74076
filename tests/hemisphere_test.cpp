// Floating hemisphere in deep water against Hulme (1982): the reference case of every BEM code.
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace tethys;
constexpr double pi = std::numbers::pi;

// Hulme, A. (1982) "The wave forces acting on a floating hemisphere undergoing forced periodic
// oscillations", J. Fluid Mech. 121, 443–463. Non-dimensional A/(ρ 2/3 π a³), B/(ρ ω 2/3 π a³).
// Table 1 (heave) and Table 2 (surge), rows K a = 0.5 and 1.0.
struct HulmeRow {
  double ka, heave_a, heave_b, surge_a, surge_b;
};
constexpr HulmeRow hulme[] = {{0.5, 0.5861, 0.3391, 0.6439, 0.0987}, {1.0, 0.4284, 0.2484, 0.5740, 0.3535}};

struct Coefficients {
  double heave_a, heave_b, surge_a, surge_b;
};

Coefficients solve_hemisphere(int n_polar, int n_azimuth, double ka) {
  const double a = 1.0;
  const PanelMesh mesh = make_floating_hemisphere(a, n_polar, n_azimuth);
  bem::Environment env;
  env.g = 9.81;
  bem::BemSolver solver(mesh, env);
  const double omega = std::sqrt(ka * env.g / a);
  const bem::FrequencyResult r = solver.solve(omega, {0.0});
  const double scale = env.rho * 2.0 / 3.0 * pi * a * a * a;
  return {r.added_mass(2, 2) / scale, r.radiation_damping(2, 2) / (omega * scale), r.added_mass(0, 0) / scale,
          r.radiation_damping(0, 0) / (omega * scale)};
}

// ~1000 panels (16 × 64): within 1% of Hulme in heave and surge, A and B (the target; an
// open solver reaches 0.4% on such a mesh). The error must fall as the mesh is refined.
TEST(HemisphereHulme, HeaveAndSurgeWithinOnePercentAndConverging) {
  for (const HulmeRow& row : hulme) {
    const Coefficients coarse = solve_hemisphere(8, 32, row.ka);
    const Coefficients fine = solve_hemisphere(16, 64, row.ka);
    const double ref[4] = {row.heave_a, row.heave_b, row.surge_a, row.surge_b};
    const double c[4] = {coarse.heave_a, coarse.heave_b, coarse.surge_a, coarse.surge_b};
    const double f[4] = {fine.heave_a, fine.heave_b, fine.surge_a, fine.surge_b};
    const char* names[4] = {"heave A", "heave B", "surge A", "surge B"};
    for (int q = 0; q < 4; ++q) {
      const double e_coarse = std::abs(c[q] / ref[q] - 1), e_fine = std::abs(f[q] / ref[q] - 1);
      std::printf("ka %.1f %s: Hulme %.4f, 256 panels %.4f (%.2f%%), 1024 panels %.4f (%.2f%%)\n", row.ka, names[q], ref[q],
                  c[q], 100 * e_coarse, f[q], 100 * e_fine);
      EXPECT_LT(e_fine, 0.01) << names[q] << " at ka " << row.ka;
      EXPECT_LT(e_fine, e_coarse + 1e-3) << names[q] << " does not converge at ka " << row.ka;
    }
  }
}

}  // namespace

namespace {

// Long-wave limit of the heave excitation (Newman 1977 §6.18): as K a → 0 the diffraction force
// tends to C33 − ω² (ρ V + A33). This checks the phase of the incident-wave normal velocity on
// the right-hand side, to which Haskind-vs-diffraction is blind (both use it). At K a = 0.01 the
// remaining O((Ka)²) terms are below 1e-3.
TEST(HemisphereHulme, HeaveExcitationLongWaveLimit) {
  const PanelMesh mesh = make_floating_hemisphere(1.0, 8, 32);
  bem::Environment env;
  bem::BemSolver solver(mesh, env);
  const double omega = std::sqrt(0.01 * env.g);
  const bem::FrequencyResult r = solver.solve(omega, {0.0, 60.0});
  const double limit = solver.hydrostatics().stiffness(2, 2) - omega * omega * (env.rho * solver.hydrostatics().volume + r.added_mass(2, 2));
  for (const auto& x : r.excitation_diffraction) {
    EXPECT_NEAR(x(2).real() / limit, 1.0, 1e-3);
    EXPECT_LT(std::abs(x(2).imag()), 1e-3 * limit);
  }
}

}  // namespace
