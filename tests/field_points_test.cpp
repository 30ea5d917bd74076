// Field points: the free-surface elevation and the fluid velocity around a bottom-mounted vertical
// cylinder against the MacCamy & Fuchs (1954) diffraction solution, the incident wave far away
// (fixed and floating body), and bad points refused.
#include "bem/field_point_response.hpp"
#include "bem/free_floating.hpp"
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

// Σ_n ε_n (−i)^n [J_n(kr) − J_n'(ka) H_n(kr)/H_n'(ka)] cos nθ and its r and θ derivatives.
struct MacCamyFuchs {
  cdouble value{0}, d_dr{0}, d_dtheta{0};
};
MacCamyFuchs maccamy_fuchs(double k, double a, double r, double theta) {
  auto jp = [](int n, double x) { return n == 0 ? -std::cyl_bessel_j(1, x) : 0.5 * (std::cyl_bessel_j(n - 1, x) - std::cyl_bessel_j(n + 1, x)); };
  auto yp = [](int n, double x) { return n == 0 ? -std::cyl_neumann(1, x) : 0.5 * (std::cyl_neumann(n - 1, x) - std::cyl_neumann(n + 1, x)); };
  MacCamyFuchs out;
  for (int n = 0; n < 60; ++n) {
    const cdouble c = jp(n, k * a) / cdouble(jp(n, k * a), -yp(n, k * a));
    const cdouble f = std::cyl_bessel_j(n, k * r) - c * cdouble(std::cyl_bessel_j(n, k * r), -std::cyl_neumann(n, k * r));
    const cdouble df = k * (jp(n, k * r) - c * cdouble(jp(n, k * r), -yp(n, k * r)));
    const cdouble w = (n == 0 ? 1.0 : 2.0) * std::pow(cdouble(0, -1), n);
    out.value += w * f * std::cos(n * theta);
    out.d_dr += w * df * std::cos(n * theta);
    out.d_dtheta += -w * f * static_cast<double>(n) * std::sin(n * theta);
  }
  return out;
}

// Velocity at submerged points 1.5a and 2a from the same bottom-mounted cylinder, k a = 1: the
// exact field is φ = (ig/ω) cosh k(z+h)/cosh kh · Σ(...) above; BEM within 2% of the incident
// wave's velocity amplitude (g k/ω) Z(z) (the discretisation error of the elevation test above).
TEST(FieldPoints, VelocityAroundBottomMountedCylinderMatchesMacCamyFuchs) {
  const double a = 1.0, h = 3.0, k = 1.0;
  const PanelMesh mesh = make_vertical_cylinder(a, h, 48, 12, 0, false);
  bem::Environment env;
  env.depth = h;
  bem::BemSolver solver(mesh, env);
  const double omega = std::sqrt(env.g * k * std::tanh(k * h));
  const bem::FrequencyResult r = solver.solve(omega, {0.0});
  std::vector<Vec3> points;
  for (double rr : {1.5, 2.0}) {
    for (double th : {0.3, 1.6, 2.9}) points.emplace_back(rr * a * std::cos(th), rr * a * std::sin(th), -0.6);
  }
  const bem::FieldPointResult f = solver.field_points(r, {0.0}, points);
  for (std::size_t q = 0; q < points.size(); ++q) {
    const Vec3& x = points[q];
    const double rr = std::hypot(x.x(), x.y()), th = std::atan2(x.y(), x.x());
    const double Z = std::cosh(k * (x.z() + h)) / std::cosh(k * h), dZ = k * std::sinh(k * (x.z() + h)) / std::cosh(k * h);
    const MacCamyFuchs m = maccamy_fuchs(k, a, rr, th);
    const cdouble c(0, env.g / omega);
    const cdouble ur = c * Z * m.d_dr, ut = c * Z * m.d_dtheta / rr;
    const cdouble exact[3] = {ur * std::cos(th) - ut * std::sin(th), ur * std::sin(th) + ut * std::cos(th), c * dZ * m.value};
    const double scale = env.g * k / omega * Z;
    for (int comp = 0; comp < 3; ++comp) {
      const cdouble ours = f.diffraction_velocity[comp](static_cast<Eigen::Index>(q), 0);
      std::printf("point %zu component %d: |v| MacCamy-Fuchs %.4f, BEM %.4f m/s per m\n", q, comp, std::abs(exact[comp]), std::abs(ours));
      EXPECT_LT(std::abs(ours - exact[comp]), 0.02 * scale) << "point " << q << " component " << comp;
    }
  }
}

// Far from a freely floating hemisphere (K a = 1, mass ρV, CoG 0.3 a down) the disturbance of the
// elevation, scattered and radiated, dies out like 1/√(kr) (the outgoing ring wave): 4× farther,
// half as large (20% allowed for the local waves still there at the nearer point), and small
// (< 0.05 of the incident amplitude) at kr = 400; the velocity there is the incident wave's.
TEST(FieldPoints, FarFromAFloatingBodyTheWaveIsTheIncidentWave) {
  const double a = 1.0;
  const PanelMesh mesh = make_floating_hemisphere(a, 8, 24);
  bem::Environment env;
  bem::BemSolver solver(mesh, env);
  const double omega = std::sqrt(env.g / a);
  const bem::FrequencyResult r = solver.solve(omega, {0.0});
  const bem::EquilibriumBody body =
      bem::equilibrium_body(solver.hydrostatics().volume, Vec3(0, 0, -0.3 * a), Vec3::Constant(0.35 * a), Vec3::Zero(), env);
  const std::vector<bem::Vec6c> motions =
      bem::free_floating_motions(r, body.mass_matrix, solver.hydrostatics().stiffness + body.gravity_stiffness);
  const std::vector<Vec3> points{Vec3(-25.0, 0, 0), Vec3(-100.0, 0, 0), Vec3(-400.0, 0, 0), Vec3(-400.0, 0, -0.5)};
  const bem::FieldPointResult f = solver.field_points(r, {0.0}, points);
  const bem::FieldPointResponse response = bem::field_point_response(f, omega, points, env, motions);
  ASSERT_TRUE(response.floating());
  double disturbance[3];
  for (int q = 0; q < 3; ++q) {
    const cdouble incident = cdouble(0, -omega / env.g) * f.incident_potential(q, 0);
    disturbance[q] = std::abs(response.elevation_floating(q, 0) - incident);
    std::printf("kr = %.0f: |eta - eta_I| = %.4f (floating), %.4f (fixed)\n", -points[q].x(), disturbance[q],
                std::abs(response.elevation(q, 0) - incident));
  }
  EXPECT_NEAR(disturbance[0] / disturbance[1], 2.0, 0.4);
  EXPECT_NEAR(disturbance[1] / disturbance[2], 2.0, 0.4);
  EXPECT_LT(disturbance[2], 0.05);
  // Submerged point: the velocity is the incident one to the same 1/√(kr) disturbance.
  const double incident_speed = env.g / omega * std::exp(-0.5);  // |∇φ_I| = (g k/ω) e^{kz}
  EXPECT_NEAR(std::abs(response.velocity_floating[0](3, 0)), incident_speed, 0.05 * incident_speed);
  EXPECT_NEAR(std::abs(response.velocity_floating[2](3, 0)), incident_speed, 0.05 * incident_speed);
  EXPECT_FALSE(response.on_free_surface[3]);
  EXPECT_NEAR(std::abs(response.pressure_floating(3, 0)), env.rho * env.g * std::exp(-0.5), 0.05 * env.rho * env.g);
}

}  // namespace
