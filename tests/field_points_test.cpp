// Field points: the free-surface elevation around a bottom-mounted vertical cylinder against the
// MacCamy & Fuchs (1954) diffraction solution, the incident wave far away, and bad points refused.
#include "bem/solver.hpp"
#include "mesher/errors.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

namespace {

using namespace tethys;
using cdouble = std::complex<double>;

// η/A = Σ_n ε_n (−i)^n [J_n(kr) − J_n'(ka) H_n(kr)/H_n'(ka)] cos nθ, H = H^(2) (e^{iωt}).
cdouble maccamy_fuchs_elevation(double k, double a, double r, double theta) {
  cdouble sum = 0;
  for (int n = 0; n < 60; ++n) {
    const double jn = std::cyl_bessel_j(n, k * r), yn = std::cyl_neumann(n, k * r);
    const double jpa = n == 0 ? -std::cyl_bessel_j(1, k * a) : 0.5 * (std::cyl_bessel_j(n - 1, k * a) - std::cyl_bessel_j(n + 1, k * a));
    const double ypa = n == 0 ? -std::cyl_neumann(1, k * a) : 0.5 * (std::cyl_neumann(n - 1, k * a) - std::cyl_neumann(n + 1, k * a));
    const cdouble term = (jn - jpa * cdouble(jn, -yn) / cdouble(jpa, -ypa)) * std::pow(cdouble(0, -1), n) * std::cos(n * theta);
    sum += (n == 0 ? 1.0 : 2.0) * term;
  }
  return sum;
}

// Bottom-mounted cylinder a = 1 m, h = 3 m, 48 × 12 panels, k a = 1: elevation at r = 1.3a and
// 2a, upwave, downwave and abeam, within 2% of the incident amplitude (the run-up target).
TEST(FieldPoints, ElevationAroundBottomMountedCylinder) {
  const double a = 1.0, h = 3.0, k = 1.0;
  const PanelMesh mesh = make_vertical_cylinder(a, h, 48, 12, 0, false);
  bem::Environment env;
  env.depth = h;
  bem::BemSolver solver(mesh, env);
  const double omega = std::sqrt(env.g * k * std::tanh(k * h));
  const bem::FrequencyResult r = solver.solve(omega, {0.0});
  std::vector<Vec3> points;
  std::vector<double> radius, angle;
  for (double rr : {1.3, 2.0}) {
    for (double th : {0.0, 0.5 * std::numbers::pi, std::numbers::pi}) {
      points.emplace_back(rr * a * std::cos(th) + 1e-3, rr * a * std::sin(th), 0.0);
      radius.push_back(std::hypot(points.back().x(), points.back().y()));
      angle.push_back(std::atan2(points.back().y(), points.back().x()));
    }
  }
  points.emplace_back(40.0, 25.0, 0.0);  // far away: the scattered wave has decayed like 1/√(kr)
  const bem::FieldPointResult f = solver.field_points(r, {0.0}, points);
  for (std::size_t q = 0; q + 1 < points.size(); ++q) {
    const cdouble exact = maccamy_fuchs_elevation(k, a, radius[q], angle[q]);
    const cdouble ours = f.diffraction_elevation(static_cast<Eigen::Index>(q), 0);
    std::printf("r/a %.2f theta %5.1f deg: |eta| MacCamy-Fuchs %.4f, BEM %.4f\n", radius[q] / a, angle[q] * 180 / std::numbers::pi,
                std::abs(exact), std::abs(ours));
    EXPECT_LT(std::abs(ours - exact), 0.02) << "point " << q;
  }
  const Eigen::Index far = static_cast<Eigen::Index>(points.size() - 1);
  const cdouble incident = cdouble(0, -omega / env.g) * f.incident_potential(far, 0);
  EXPECT_NEAR(std::abs(incident), 1.0, 1e-12);
  EXPECT_LT(std::abs(f.diffraction_elevation(far, 0) - maccamy_fuchs_elevation(k, a, std::hypot(40.0, 25.0), std::atan2(25.0, 40.0))), 0.02);
}

TEST(FieldPoints, PointsInsideOrOnTheBodyAreRefused) {
  const PanelMesh mesh = make_vertical_cylinder(1.0, 1.0, 24, 6, 3, true);
  bem::BemSolver solver(mesh, bem::Environment{});
  const bem::FrequencyResult r = solver.solve(1.0, {0.0});
  for (const Vec3& bad : {Vec3(0.2, 0.1, -0.5), Vec3(1.0, 0.0, -0.5), Vec3(3.0, 0.0, 0.5)}) {
    EXPECT_THROW((void)solver.field_points(r, {0.0}, {Vec3(3, 3, -0.2), bad}), InputError);
  }
  EXPECT_NO_THROW((void)solver.field_points(r, {0.0}, {Vec3(3, 3, -0.2)}));
}

}  // namespace
