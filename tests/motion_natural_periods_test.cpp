// Natural periods: closed forms with constant added mass (uncoupled and a coupled surge–pitch pair),
// the per-mode fixed point with frequency-dependent added mass, and the interpolation of the
// HydroDatabase it reads A(ω) from.
#include "motion/hydro_coefficients.hpp"
#include "motion/natural_periods.hpp"
#include "mesher/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

using namespace tethys;
using namespace tethys::motion;
constexpr double two_pi = 2 * std::numbers::pi;

TEST(MotionNaturalPeriods, UncoupledSystemWithConstantAddedMassGivesTheClosedForm) {
  const Vec6 m = (Vec6() << 4e7, 4e7, 4e7, 5e10, 5e10, 6e10).finished();
  const Vec6 a = (Vec6() << 3e7, 3e7, 1.5e7, 2e10, 2e10, 3e10).finished();
  const Vec6 c = (Vec6() << 5e5, 6e5, 7e8, 9e11, 8e11, 2e9).finished();
  const NaturalPeriods p =
      natural_periods(m.asDiagonal(), c.asDiagonal(), [&](double) { return Mat6(a.asDiagonal()); });
  for (int d = 0; d < 6; ++d) {
    const double expected = two_pi * std::sqrt((m(d) + a(d)) / c(d));
    std::printf("%s: %.6f s (closed form %.6f s), %d iterations\n", mode_names[d], p.modes[d].period, expected,
                p.modes[d].iterations);
    EXPECT_NEAR(p.modes[d].period, expected, 1e-10 * expected) << mode_names[d];
    EXPECT_EQ(p.modes[d].dof, d);
    EXPECT_TRUE(p.modes[d].converged);
    EXPECT_LE(p.modes[d].iterations, 2);
  }
}

// Surge–pitch pair with mass coupling M15 = m z_G: ω² are the roots of det(C − ω² M) = 0,
//   (M11 M55 − M15²) λ² − (M11 C55 + M55 C11) λ + C11 C55 = 0.
TEST(MotionNaturalPeriods, CoupledSurgePitchPairGivesTheQuadraticRoots) {
  Mat6 m = Mat6::Identity(), c = Mat6::Identity();
  const double m11 = 2e7, m55 = 3e10, m15 = 2e7 * 8.0, c11 = 4e5, c55 = 6e11;
  m(0, 0) = m11, m(4, 4) = m55, m(0, 4) = m(4, 0) = m15;
  c(0, 0) = c11, c(4, 4) = c55;
  const NaturalPeriods p = natural_periods(m, c, [](double) { return Mat6(Mat6::Zero()); });
  const double qa = m11 * m55 - m15 * m15, qb = -(m11 * c55 + m55 * c11), qc = c11 * c55;
  const double disc = std::sqrt(qb * qb - 4 * qa * qc);
  const double low = (-qb - disc) / (2 * qa), high = (-qb + disc) / (2 * qa);
  EXPECT_NEAR(p.modes[0].period, two_pi / std::sqrt(low), 1e-9 * p.modes[0].period);   // surge: the slow root
  EXPECT_NEAR(p.modes[4].period, two_pi / std::sqrt(high), 1e-9 * p.modes[4].period);  // pitch: the fast one
}

// With A33(ω) = a0 + a1 ω the heave period is the fixed point T = 2π √((m + A33(2π/T))/c); the
// iteration starts from A(15 s) and must land on it.
TEST(MotionNaturalPeriods, FrequencyDependentAddedMassIsIteratedToTheFixedPoint) {
  const double mass = 4e7, c33 = 1.2e8, a0 = 3e7, a1 = -1e7;
  Mat6 m = Mat6::Identity(), c = Mat6::Identity();
  m(2, 2) = mass, c(2, 2) = c33;
  const auto added = [&](double omega) {
    Mat6 a = Mat6::Zero();
    a(2, 2) = a0 + a1 * omega;
    return a;
  };
  const NaturalPeriods p = natural_periods(m, c, added);
  const double t = p.modes[2].period;
  const double residual = t - two_pi * std::sqrt((mass + a0 + a1 * two_pi / t) / c33);
  const double t15 = two_pi * std::sqrt((mass + a0 + a1 * two_pi / 15) / c33);
  std::printf("heave: %.8f s after %d iterations (first estimate with A(15 s): %.8f s)\n", t, p.modes[2].iterations,
              t15);
  EXPECT_TRUE(p.modes[2].converged);
  EXPECT_GT(p.modes[2].iterations, 2);
  EXPECT_LT(std::abs(residual), 1e-5 * t);
  EXPECT_GT(std::abs(t - t15), 1e-3) << "the test would not see the iteration";
}

TEST(MotionNaturalPeriods, ModeWithoutStiffnessHasInfinitePeriod) {
  Mat6 c = Mat6::Identity();
  c(5, 5) = 0;  // free yaw
  const NaturalPeriods p = natural_periods(Mat6::Identity(), c, [](double) { return Mat6(Mat6::Zero()); });
  EXPECT_TRUE(std::isinf(p.modes[5].period));
  EXPECT_NEAR(p.modes[0].period, two_pi, 1e-12);
}

// Linear interpolation in ω (clamped outside the solved range) and in heading.
TEST(MotionHydroCoefficients, InterpolatesLinearlyInFrequencyAndHeading) {
  bem::HydroDatabase db;
  db.heading_deg = {0.0, 90.0};
  for (double w : {1.0, 0.5}) {  // out of order on purpose
    bem::FrequencyResult f;
    f.omega = w;
    f.added_mass = w * Mat6::Identity();
    f.radiation_damping = 2 * w * Mat6::Identity();
    f.excitation_diffraction = {Vec6c::Constant(std::complex<double>(w, 0)), Vec6c::Constant(std::complex<double>(0, w))};
    db.frequencies.push_back(f);
  }
  const HydroCoefficients h(db);
  EXPECT_NEAR(h.added_mass(0.75)(0, 0), 0.75, 1e-15);
  EXPECT_NEAR(h.radiation_damping(0.6)(3, 3), 1.2, 1e-15);
  EXPECT_NEAR(h.added_mass(0.1)(2, 2), 0.5, 1e-15) << "clamped below the range";
  EXPECT_NEAR(h.added_mass(3.0)(2, 2), 1.0, 1e-15) << "clamped above the range";
  const std::complex<double> x = h.excitation(1.0, 45.0)(0);
  EXPECT_NEAR(x.real(), 0.5, 1e-15);
  EXPECT_NEAR(x.imag(), 0.5, 1e-15);
  EXPECT_THROW((void)h.excitation(1.0, 180.0), InputError) << "180 deg lies outside {0, 90}";
}

}  // namespace
