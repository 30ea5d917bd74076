// Drag linearisation: the regular-wave 8/(3π) and the stochastic √(8/π)σ (Borgman) closed forms,
// Krolikowski & Gay's Gaussian forms with current, and the RAO iteration on a single Morison
// cylinder, fixed (σ from the undisturbed wave) and free in surge (self-consistent at convergence).
#include "motion/rao.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace tethys;
using namespace tethys::motion;
constexpr double pi = std::numbers::pi;

TEST(MotionDrag, RegularWaveGainIsEightOverThreePi) {
  const double u0 = 2.3;
  const DragLinearisation d = linearise_drag_regular(Eigen::Vector2d::Zero(), Eigen::Vector2cd(u0, 0));
  EXPECT_NEAR(d.gain(0, 0), 8 * u0 / (3 * pi), 1e-9 * u0);
  EXPECT_NEAR(d.mean.norm(), 0, 1e-12);
  // A current stronger than the wave never reverses the flow: |u|u = U² + 2Uũ + ũ², gain 2U exactly,
  // mean U² + u0²/2.
  const double u = 3.0;
  const DragLinearisation c = linearise_drag_regular(Eigen::Vector2d(u, 0), Eigen::Vector2cd(std::complex<double>(0, 1.2), 0));
  EXPECT_NEAR(c.gain(0, 0), 2 * u, 1e-9);
  EXPECT_NEAR(c.mean(0), u * u + 1.2 * 1.2 / 2, 1e-9);
}

// An orbit that is (nearly) a straight line, as a column's relative velocity in an oblique wave:
// the gain across it is the least-squares limit 2⟨sin²φ |u|⟩ = 4 u0/(3π) (no current), to the
// 720-point rule's 3e-5 (|u| has a kink: O(N⁻²)), reached continuously from elliptic orbits of
// minor/major ratio δ (error O(δ)), and without the rounding noise of cov/λ₀ that the quotient
// alone had near λ₀ = 1e-12 λ₁ (1e-4, which stalled the RAO iteration).
TEST(MotionDrag, RegularGainAcrossAStraightOrbitIsContinuous) {
  const double u0 = 1.7;
  const Eigen::Vector2d along(std::sqrt(0.5), std::sqrt(0.5)), across(-std::sqrt(0.5), std::sqrt(0.5));
  const auto gain_across = [&](double delta) {
    const Eigen::Vector2cd amplitude = u0 * along.cast<std::complex<double>>() +
                                       std::complex<double>(0, delta * u0) * across.cast<std::complex<double>>();
    const DragLinearisation d = linearise_drag_regular(Eigen::Vector2d::Zero(), amplitude);
    return across.dot(d.gain * across);
  };
  const double limit = 4 * u0 / (3 * pi), quadrature = 3e-5 * limit;
  EXPECT_NEAR(gain_across(0.0), limit, quadrature);
  for (const double delta : {1e-2, 1e-3, 1e-4, 1e-6}) {
    EXPECT_NEAR(gain_across(delta), limit, 2 * delta * u0 + quadrature) << delta;
  }
  // Smooth in δ where the quotient was noisy.
  for (const double delta : {1e-5, 1e-6, 1e-7}) {
    EXPECT_NEAR(gain_across(delta), gain_across(0.1 * delta), 2 * delta * u0) << delta;
  }
  // Along the orbit, the 8/(3π) of the straight line.
  const Eigen::Vector2cd straight = u0 * along.cast<std::complex<double>>();
  EXPECT_NEAR(along.dot(linearise_drag_regular(Eigen::Vector2d::Zero(), straight).gain * along), 8 * u0 / (3 * pi), 1e-9 * u0);
}

// Gaussian u ~ N(U, σ²): gain E[2|u|] and mean E[|u|u] against the closed forms (K&G 1980); U = 0
// gives Borgman's √(8/π) σ. The quadrature splits at the kink: agreement to 1e-9.
TEST(MotionDrag, StochasticGainMatchesBorgmanAndKrolikowskiGay) {
  const double sigma = 0.8;
  EXPECT_NEAR(drag_gain_stochastic_1d(0, sigma), std::sqrt(8 / pi) * sigma, 1e-15);
  for (double ratio : {0.0, 0.3, 1.0, 2.5, -1.5}) {
    const double u = ratio * sigma;
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    cov(0, 0) = sigma * sigma;
    const DragLinearisation d = linearise_drag_stochastic(Eigen::Vector2d(u, 0), cov);
    const double gain = drag_gain_stochastic_1d(u, sigma), mean = drag_mean_stochastic_1d(u, sigma);
    std::printf("U/sigma %.1f: gain %.10f (closed form %.10f), mean %.10f (%.10f)\n", ratio, d.gain(0, 0), gain,
                d.mean(0), mean);
    EXPECT_NEAR(d.gain(0, 0), gain, 1e-9 * sigma);
    EXPECT_NEAR(d.mean(0), mean, 1e-9 * sigma * sigma);
  }
  // Isotropic 2D, no current: E[|u| I + uuᵀ/|u|] = (3/2) E|u| I, E|u| = σ √(π/2) (Rayleigh). The 2D
  // polar rule is smooth here: agreement to 1e-9.
  const DragLinearisation iso = linearise_drag_stochastic(Eigen::Vector2d::Zero(), sigma * sigma * Eigen::Matrix2d::Identity());
  EXPECT_NEAR(iso.gain(0, 0), 1.5 * sigma * std::sqrt(pi / 2), 1e-9);
  EXPECT_NEAR(iso.gain(0, 1), 0, 1e-12);
}

/// A vertical cylinder (D = 2 m, Cd = 1, from z = −25 m to above the surface) on a body whose
/// only soft mode is surge (m, c); all other modes are held by a very stiff spring.
struct CylinderCase {
  LinearSystem system;
  bem::Environment env;
  RaoOptions options;
};

CylinderCase cylinder_case(double surge_mass, double surge_stiffness) {
  CylinderCase c;
  MorisonElement e;
  e.name = "cylinder";
  e.end_a = Vec3(0, 0, -25);
  e.end_b = Vec3(0, 0, 5);
  e.diameter = 2;
  e.drag_coefficient = 1;
  e.strips = 12;
  c.system.strips = morison_strips({e}, Pose{}, Vec3::Zero(), c.env.rho);
  c.system.mass = Mat6::Identity() * 1e6;
  c.system.stiffness = Mat6::Identity() * 1e15;
  c.system.mass(0, 0) = surge_mass;
  c.system.stiffness(0, 0) = surge_stiffness;
  for (int k = 0; k < 120; ++k) c.options.omega.push_back(0.2 + 0.015 * k);
  c.options.heading_deg = {0.0};
  c.options.drag = DragLinearisationKind::stochastic;
  c.options.spectrum = make_jonswap(8.0, 11.0, 3.3);
  c.options.tolerance = 1e-10;
  return c;
}

// Held fixed, the relative velocity is the undisturbed wave's, σ_u(z)² = ∫ S ω² e^{2kz} dω (deep
// water) on the same grid, and B11 = Σ ½ρ Cd D ℓ √(8/π) σ_u at the strips (Borgman) — with a current
// U, K&G's gain E[2|u|] instead. Agreement to 1e-8: only the iteration tolerance separates them.
TEST(MotionDrag, FixedCylinderDampingIsBorgmansWithAndWithoutCurrent) {
  for (double current : {0.0, 0.7}) {
    CylinderCase c = cylinder_case(1e6, 1e15);
    if (current > 0) c.options.current.points = {{0.0, current, 0.0}};
    const HydroCoefficients none{bem::HydroDatabase{}};
    const RaoResult r = solve_raos(c.system, none, c.env, c.options);
    const HeadingRao& h = r.headings[0];
    ASSERT_TRUE(h.converged);
    const std::vector<double> w = trapezoid_weights(r.omega);
    double expected = 0;
    for (const MorisonStrip& s : c.system.strips) {
      double var = 0;
      for (std::size_t k = 0; k < r.omega.size(); ++k) {
        const double om = r.omega[k];
        var += w[k] * c.options.spectrum(om) * om * om * std::exp(2 * om * om / c.env.g * s.point.z());
      }
      expected += s.drag_factor * drag_gain_stochastic_1d(current, std::sqrt(var));
    }
    std::printf("current %.1f m/s: B11 %.6e (Borgman/K&G %.6e), %d iterations\n", current, h.viscous_damping[0](0, 0),
                expected, h.iterations);
    EXPECT_NEAR(h.viscous_damping[0](0, 0), expected, 1e-8 * expected);
  }
}

// Free in surge near a resonance inside the spectrum: the iteration converges, and at convergence the
// damping equals Borgman's formula evaluated with the σ of the relative velocity that the final
// RAOs give (recomputed here independently of the solver).
TEST(MotionDrag, FreeCylinderIterationConvergesToItsOwnBorgmanDamping) {
  const double m = 4e5, k = m * std::pow(2 * pi / 9.0, 2);  // 9 s surge period
  CylinderCase c = cylinder_case(m, k);
  c.options.relaxation = 0.5;
  const HydroCoefficients none{bem::HydroDatabase{}};
  const RaoResult r = solve_raos(c.system, none, c.env, c.options);
  const HeadingRao& h = r.headings[0];
  ASSERT_TRUE(h.converged) << "change " << h.change;
  const std::vector<double> w = trapezoid_weights(r.omega);
  double expected = 0;
  for (const MorisonStrip& s : c.system.strips) {
    double var = 0;
    for (std::size_t q = 0; q < r.omega.size(); ++q) {
      const double om = r.omega[q];
      const std::complex<double> ur = om * std::exp(om * om / c.env.g * s.point.z()) -
                                      std::complex<double>(0, om) * h.rao[q](0);
      var += w[q] * c.options.spectrum(om) * std::norm(ur);
    }
    expected += s.drag_factor * std::sqrt(8 / pi) * std::sqrt(var);
  }
  const double b = h.viscous_damping[0](0, 0);
  std::printf("free surge: B11 %.6e (Borgman from final RAOs %.6e), %d iterations\n", b, expected, h.iterations);
  EXPECT_NEAR(b, expected, 1e-7 * expected);
  EXPECT_GT(h.iterations, 3);
  EXPECT_LT(h.iterations, 100);
}

// Regular waves, free in surge: the final gain is 8/(3π) of the relative-velocity amplitude for the
// given wave amplitude at every strip and frequency.
TEST(MotionDrag, RegularWaveIterationConvergesToEightOverThreePi) {
  const double m = 4e5, k = m * std::pow(2 * pi / 9.0, 2);
  CylinderCase c = cylinder_case(m, k);
  c.options.drag = DragLinearisationKind::regular;
  c.options.regular_wave_amplitude = 3.0;
  c.options.omega = {0.5, 2 * pi / 9.0, 1.0};
  const HydroCoefficients none{bem::HydroDatabase{}};
  const RaoResult r = solve_raos(c.system, none, c.env, c.options);
  const HeadingRao& h = r.headings[0];
  ASSERT_TRUE(h.converged);
  for (std::size_t q = 0; q < r.omega.size(); ++q) {
    const double om = r.omega[q];
    double expected = 0;
    for (const MorisonStrip& s : c.system.strips) {
      const std::complex<double> ur = om * std::exp(om * om / c.env.g * s.point.z()) -
                                      std::complex<double>(0, om) * h.rao[q](0);
      expected += s.drag_factor * 8 / (3 * pi) * 3.0 * std::abs(ur);
    }
    EXPECT_NEAR(h.viscous_damping[q](0, 0), expected, 1e-7 * expected) << "omega " << om;
  }
}

}  // namespace
