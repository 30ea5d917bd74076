// Irregular-frequency removal: a truncated vertical cylinder (radius a, draft T) has its first
// irregular frequency where the interior Dirichlet sloshing problem resonates,
// K = j01/a · coth(j01 T/a) with j01 = 2.4048 (first zero of J0) — John 1950; Lee, Newman & Zhu 1996.
// Without the lid the heave damping and excitation show a spike there; with the extended boundary
// condition they are smooth, and away from it the lid changes A, B, X by less than 1%.
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace tethys;

struct Sample {
  double omega, b33, x3, a11;
};

std::vector<Sample> sweep(bool lid, const std::vector<double>& omegas) {
  const PanelMesh mesh = make_vertical_cylinder(1.0, 1.0, 32, 8, 4, true);
  bem::Environment env;
  bem::SolverOptions options;
  options.remove_irregular_frequencies = lid;
  bem::BemSolver solver(mesh, env, options);
  std::vector<Sample> out;
  for (double w : omegas) {
    const bem::FrequencyResult r = solver.solve(w, {0.0});
    out.push_back({w, r.radiation_damping(2, 2), std::abs(r.excitation_diffraction[0](2)), r.added_mass(0, 0)});
  }
  return out;
}

// Largest deviation of the middle sample from the mean of its neighbours, relative to the value:
// a smooth curve sampled this finely deviates by well under 1%, a spike by much more.
double roughness(const std::vector<Sample>& s, double Sample::*q) {
  double worst = 0;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    const double mid = 0.5 * (s[i - 1].*q + s[i + 1].*q);
    worst = std::max(worst, std::abs(s[i].*q - mid) / std::abs(mid));
  }
  return worst;
}

TEST(IrregularFrequency, LidRemovesTheSpikeAndLeavesTheRestAlone) {
  const double j01 = 2.404825557695773, a = 1.0, T = 1.0, g = 9.80665;
  const double K = j01 / a / std::tanh(j01 * T / a);
  const double omega_irr = std::sqrt(K * g);
  std::vector<double> omegas;
  for (int k = -3; k <= 3; ++k) omegas.push_back(omega_irr * (1 + 0.01 * k));
  const std::vector<Sample> plain = sweep(false, omegas), lidded = sweep(true, omegas);
  const double rough_plain = std::max(roughness(plain, &Sample::b33), roughness(plain, &Sample::x3));
  const double rough_lid = std::max(roughness(lidded, &Sample::b33), roughness(lidded, &Sample::x3));
  std::printf("first irregular frequency %.4f rad/s: roughness of B33 and |X3| without lid %.3g, with lid %.3g\n", omega_irr,
              rough_plain, rough_lid);
  EXPECT_GT(rough_plain, 0.05) << "no spike without the lid: the test would not see a failure";
  EXPECT_LT(rough_lid, 0.01);
  // Away from the irregular frequency the lid changes nothing of substance (< 1%).
  const std::vector<double> away{0.8, 1.6};
  const std::vector<Sample> p = sweep(false, away), l = sweep(true, away);
  for (std::size_t i = 0; i < away.size(); ++i) {
    EXPECT_NEAR(l[i].b33 / p[i].b33, 1.0, 0.01) << "omega " << away[i];
    EXPECT_NEAR(l[i].x3 / p[i].x3, 1.0, 0.01) << "omega " << away[i];
    EXPECT_NEAR(l[i].a11 / p[i].a11, 1.0, 0.01) << "omega " << away[i];
  }
}

}  // namespace
