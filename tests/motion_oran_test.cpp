// Oran (1983, OTC 4640) continuous tethers: the roots of (λL) tan(λL) = β against the paper's
// Table 1, the bounds it quotes for the secondary roots, its steel constants (eqs. 15 and 26), and
// the 6-DOF eigen-analysis with one third of the tether mass lumped at the top against eq. 28.
#include "motion/natural_periods.hpp"
#include "motion/oran.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace tethys;
using namespace tethys::motion;
constexpr double pi = std::numbers::pi;

// Oran Table 1: α1 = ω(tether mass included)/ω(ignored) vs β, "exact" (eq. 8) and "approximate"
// (one third lumped, eq. 12), three decimals. The scan's exact entry at β = 0.7 reads 0.857, which
// breaks the table's monotone sequence (0.910, ?, 0.884): x tan x = 0.7 gives x = 0.7506, α1 = 0.897,
// so the scan misread 0.897 as 0.857; that row is checked against 0.897 and reported.
struct OranRow {
  double beta, exact, approx;
};
constexpr OranRow table1[] = {{0.0, 1.000, 1.000}, {0.1, 0.984, 0.984}, {0.2, 0.968, 0.968}, {0.3, 0.953, 0.953},
                              {0.4, 0.938, 0.939}, {0.5, 0.924, 0.926}, {0.6, 0.910, 0.913}, {0.7, 0.897, 0.900},
                              {0.8, 0.884, 0.889}, {0.9, 0.872, 0.877}, {1.0, 0.860, 0.866}};

TEST(MotionOran, FrequencyEquationReproducesTable1) {
  for (const OranRow& row : table1) {
    const double exact = oran_alpha_exact(row.beta), approx = oran_alpha_lumped(row.beta);
    std::printf("beta %.1f: exact %.4f (table %.3f), lumped %.4f (table %.3f)\n", row.beta, exact, row.exact, approx,
                row.approx);
    // The table has three decimals: agreement to half a unit in the last place (+ rounding slack).
    EXPECT_NEAR(exact, row.exact, 0.0006) << "beta " << row.beta;
    EXPECT_NEAR(approx, row.approx, 0.0006) << "beta " << row.beta;
    if (row.beta > 0) {
      const double x = oran_root(row.beta, 1);
      EXPECT_NEAR(x * std::tan(x), row.beta, 1e-12);
    }
  }
  std::printf("scan reads 0.857 at beta 0.7; the root gives %.4f\n", oran_alpha_exact(0.7));
}

// "for 0 < β < 1.0, the range of λL is π < λ2 L < 3.43 and 2π < λ3 L < 6.44" (Oran, after eq. 12).
TEST(MotionOran, SecondaryRootsLieInTheQuotedRanges) {
  for (double beta : {1e-3, 0.25, 0.5, 0.75, 0.999}) {
    const double x2 = oran_root(beta, 2), x3 = oran_root(beta, 3);
    EXPECT_GT(x2, pi);
    EXPECT_LT(x2, 3.43);
    EXPECT_GT(x3, 2 * pi);
    EXPECT_LT(x3, 6.44);
  }
  EXPECT_NEAR(oran_root(1.0, 2), 3.4256, 1e-4);  // the quoted upper ends, rounded
  EXPECT_NEAR(oran_root(1.0, 3), 6.4373, 1e-4);
}

// Eq. 15: steel E = 30000 ksi, γ = 489 lb/ft³ gives T_An = 0.000119 L/(n−1) (s, ft); eq. 26: a solid
// tether with γw = 64 lb/ft³, Ca = 1 gives T_Ln = 0.0218 L/((n−1)√σ0) (s, ft, ksi). Our secondary
// periods in SI, converted, must match those constants to their three significant digits.
TEST(MotionOran, SteelConstantsOfEquations15And26) {
  const double ft = 0.3048, lbf = 4.4482216152605, g = 9.80665;
  const double ksi = 1000 * lbf / (0.0254 * 0.0254);
  const double gamma = 489 * lbf / (ft * ft * ft), gamma_w = 64 * lbf / (ft * ft * ft);
  const double L = 3000 * ft, area = 0.05, sigma0_ksi = 20;
  OranSystem s;
  s.platform_mass = 5e7;
  s.length = L;
  s.axial_stiffness = 30000 * ksi * area;
  s.mass_per_length = gamma * area / g;
  s.added_mass_per_length = gamma_w * area / g;  // Ca = 1, A_H = A
  s.mean_effective_tension = sigma0_ksi * ksi * area;
  const OranResult r = oran_analysis(s, 2);
  const double t_axial = r.axial_secondary_approx[0], t_lateral = r.lateral_secondary_approx[0];
  const double c15 = t_axial / (L / ft), c26 = t_lateral * std::sqrt(sigma0_ksi) / (L / ft);
  std::printf("eq. 15 constant %.6f (paper 0.000119), eq. 26 constant %.5f (paper 0.0218)\n", c15, c26);
  EXPECT_NEAR(c15, 0.000119, 0.0000005);
  // 2 sqrt((489 + 64)/(32.174 × 144000)) = 0.021850...: the paper cut it to 0.0218 (one unit slack).
  EXPECT_NEAR(c26, 0.0218, 0.0001);
  // n = 3 halves the n = 2 period (λL = (n−1)π).
  EXPECT_NEAR(r.axial_secondary_approx[1], t_axial / 2, 1e-12 * t_axial);
  // Exact roots lie above (n−1)π, so exact periods are a little shorter than the approximation.
  EXPECT_LT(r.axial_secondary_exact[0], t_axial);
}

// Eq. 28: T_ph = 2π √((Mp + Mav + Mt/3)/(EA/L)). The 6-DOF eigen-analysis of a TLP without
// waterplane stiffness (Oran's K_b ≈ 0) and with lumped_tether_mass must give it exactly, and the
// exact root of the frequency equation must lie between the weightless and lumped periods' trend.
TEST(MotionOran, LumpedTetherMassInTheEigenAnalysisGivesEquation28) {
  const double a = 35, d = 30, h = 1500, ea = 4e10, t0 = 1.5e7, mass_per_length = 900;
  std::vector<Tether> tethers;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      Tether k;
      k.top = Vec3(sx * a, sy * a, -d);
      k.bottom = Vec3(sx * a, sy * a, -h);
      k.axial_stiffness = ea;
      k.pretension = t0;
      k.mass_per_length = mass_per_length;
      k.diameter = 0.8;
      tethers.push_back(k);
    }
  }
  MassProperties m = MassProperties::from_radii_of_gyration(4e7, Vec3(0, 0, 5), Vec3(30, 30, 35));
  const Mat6 mm = rigid_body_mass_matrix(m, Vec3::Zero());
  const Mat6 added = (Vec6() << 2e7, 2e7, 1.5e7, 1e10, 1e10, 2e10).finished().asDiagonal();
  const std::vector<TetherState> states = tether_states(tethers, Pose{}, Vec3::Zero());
  const Mat6 c = tether_stiffness(tethers, Pose{}, Vec3::Zero()) + gravity_stiffness(m, 9.80665, Vec3::Zero());
  const Mat6 lumped = lumped_tether_mass(tethers, states, Pose{}, Vec3::Zero(), 1025);
  const auto constant = [&](double) { return added; };
  const NaturalPeriods p = natural_periods(mm + lumped, c, constant);
  const double l0 = unstretched_length(tethers[0]), l = h - d;
  const double mt = 4 * mass_per_length * l;
  const double expected = 2 * pi * std::sqrt((m.mass + added(2, 2) + mt / 3) / (4 * ea / l0));
  std::printf("heave with lumped tether mass: eigen %.6f s, Oran eq. 28 %.6f s\n", p.modes[2].period, expected);
  EXPECT_NEAR(p.modes[2].period, expected, 1e-9 * expected);

  // Oran's system from the same model, and its three heave periods.
  const OranSystem sys = oran_system(tethers, states, Pose{}, Vec3::Zero(), mm, added, 1025, 9.80665);
  EXPECT_NEAR(sys.moment_arm, a, 1e-9);
  const OranResult r = oran_analysis(sys);
  std::printf("heave: weightless %.4f s, lumped %.4f s, exact %.4f s; beta %.4f, Mt/Mp %.4f\n", r.heave.weightless,
              r.heave.lumped, r.heave.exact, r.heave.beta, r.weight_ratio);
  EXPECT_NEAR(r.weight_ratio, mt / m.mass, 1e-12);
  EXPECT_GT(r.heave.exact, r.heave.weightless);
  // Table 1 accuracy of the lumped model: within 1% of the exact root for β ≤ 1.
  EXPECT_NEAR(r.heave.lumped / r.heave.exact, 1.0, 0.01);
  EXPECT_LT(r.heave.beta, 1.0);
  // Eq. 32 inverts eq. 28 with K_b = 0: the weight ratio that gives this lumped heave period.
  const double e_mod = 2.1e11, gamma = 7850 * 9.80665;
  const double mu_a = 0.8, L = 1200, t_ph = 4.0;
  const double mu_t = oran_required_weight_ratio(e_mod, gamma, L, t_ph, mu_a, 9.80665);
  const double mp = 1.0, area = mu_t * mp * 9.80665 / (gamma * L);
  const double tph_back = 2 * pi * std::sqrt((mp * (1 + mu_a) + mu_t * mp / 3) * L / (e_mod * area));
  EXPECT_NEAR(tph_back, t_ph, 1e-9);
}

}  // namespace
