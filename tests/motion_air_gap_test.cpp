// Air gap with the field-point crest: a bottom-mounted vertical cylinder held fixed, whose
// MacCamy & Fuchs (1954) elevation gives the crest amplification |η/A| exactly; the air-gap σ of
// the sea-state statistics against the closed form from that amplification and the spectrum, far
// from the body the incident wave, the incident-only path without field points, and the radiated
// part against the BEM's own floating-body elevation.
#include "bem/field_point_response.hpp"
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"
#include "motion/morison.hpp"
#include "motion/sea_state_analysis.hpp"
#include "motion/surface_elevation.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

namespace {

using namespace tethys;
using namespace tethys::motion;
using cdouble = std::complex<double>;
constexpr double pi = std::numbers::pi;

// η/A = e^{−ikr cos θ} − Σ_n ε_n (−i)^n J_n'(ka) H_n(kr)/H_n'(ka) cos nθ, H = H^(2) (e^{iωt}): the
// incident wave in closed form (its Bessel series needs n up to ~kr terms far away), the scattered
// series converging by n ~ ka + 20.
cdouble maccamy_fuchs_elevation(double k, double a, double r, double theta) {
  cdouble sum = std::polar(1.0, -k * r * std::cos(theta));
  for (int n = 0; n < 40; ++n) {
    const double jn = std::cyl_bessel_j(n, k * r), yn = std::cyl_neumann(n, k * r);
    const double jpa = n == 0 ? -std::cyl_bessel_j(1, k * a) : 0.5 * (std::cyl_bessel_j(n - 1, k * a) - std::cyl_bessel_j(n + 1, k * a));
    const double ypa = n == 0 ? -std::cyl_neumann(1, k * a) : 0.5 * (std::cyl_neumann(n - 1, k * a) - std::cyl_neumann(n + 1, k * a));
    sum -= (n == 0 ? 1.0 : 2.0) * (jpa * cdouble(jn, -yn) / cdouble(jpa, -ypa)) * std::pow(cdouble(0, -1), n) * std::cos(n * theta);
  }
  return sum;
}

/// The cylinder (a = 1 m, standing on the sea bed in h = 3 m) solved with its field points.
struct SolvedCylinder {
  double a{1.0}, h{3.0};
  bem::HydroDatabase hydro;
  std::vector<Vec3> points;
  std::vector<bem::FieldPointResult> fields;
  SurfaceElevations surface;
};

const SolvedCylinder& cylinder() {
  static const SolvedCylinder solved = [] {
    SolvedCylinder c;
    const PanelMesh mesh = make_vertical_cylinder(c.a, c.h, 40, 10, 0, false);
    bem::Environment env;
    env.depth = c.h;
    bem::BemSolver solver(mesh, env);
    c.hydro.environment = env;
    c.hydro.heading_deg = {0.0};
    c.hydro.hydrostatics = solver.hydrostatics();
    // Upwave at r = 1.3a (the largest amplification), abeam at 2a, and far away.
    c.points = {{-1.3 * c.a, 1e-3, 0.0}, {1e-3, 2.0 * c.a, 0.0}, {-150.0, 40.0, 0.0}};
    std::vector<SurfaceElevationFrequency> frequencies;
    for (double omega : {2.0, 2.25, 2.5, 2.75, 3.0}) {
      c.hydro.frequencies.push_back(solver.solve(omega, c.hydro.heading_deg));
      c.fields.push_back(solver.field_points(c.hydro.frequencies.back(), c.hydro.heading_deg, c.points));
      frequencies.push_back(surface_elevation_frequency(c.fields.back(), omega, env.g));
    }
    c.surface = SurfaceElevations(c.points, std::vector<bool>(c.points.size(), true), c.hydro.heading_deg, frequencies, env);
    return c;
  }();
  return solved;
}

/// A fixed body for the motion solver: the cylinder's displaced mass on stiff springs in every
/// DOF (its motions ~1e-8 of the wave's: the crest is that of the body held fixed).
MotionModel fixed_cylinder(const SolvedCylinder& c) {
  MotionModel m;
  m.name = "fixed cylinder";
  const double mass = 1025.0 * pi * c.a * c.a * c.h;
  m.mass = MassProperties::from_radii_of_gyration(mass, Vec3(0, 0, -c.h / 2), Vec3(1, 1, 0.7));
  m.extra_stiffness = Mat6::Identity() * 1e12;
  return m;
}

TEST(MotionAirGap, CrestAmplificationOfABottomMountedCylinderGivesTheClosedFormSigma) {
  const SolvedCylinder& c = cylinder();
  const MotionModel model = fixed_cylinder(c);
  AnalysisOptions options;
  options.rao.omega = {2.0, 2.25, 2.5, 2.75, 3.0};
  options.rao.heading_deg = {0.0};
  const AnalysisResult base = analyse(model, c.hydro, options);
  SeaState sea;
  sea.name = "test";
  sea.hs = 0.3, sea.tp = 2.5, sea.gamma = 3.3;
  StatisticsInput input;
  input.asymmetry_factor = 1.15;
  input.deck_points = {{"upwave", c.points[0] + Vec3(0, 0, 0.8)}, {"abeam", c.points[1] + Vec3(0, 0, 0.8)},
                       {"far", c.points[2] + Vec3(0, 0, 0.8)}};
  const SeaStateStatistics field = sea_state_statistics(model, c.hydro, options, base, sea, input, &c.surface);
  const SeaStateStatistics incident = sea_state_statistics(model, c.hydro, options, base, sea, input);
  EXPECT_EQ(field.crest_source, "incident + diffracted + radiated (field points)");
  EXPECT_EQ(incident.crest_source.rfind("incident wave only", 0), 0u) << incident.crest_source;

  // Closed form on the statistics grid: σ² = ∫ S(ω) α² |η_MF(k(ω), r, θ)|² dω (the BEM's range:
  // the same trapezoidal sums), and α² ∫ S dω for the incident wave.
  const WaveSpectrum s = sea.wave_spectrum();
  const std::vector<double>& grid = field.omega;
  const std::vector<double> tw = trapezoid_weights(grid);
  const double alpha = input.asymmetry_factor;
  double m0_incident = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) m0_incident += tw[k] * s(grid[k]) * alpha * alpha;
  for (std::size_t p = 0; p < c.points.size(); ++p) {
    const double r = std::hypot(c.points[p].x(), c.points[p].y()), theta = std::atan2(c.points[p].y(), c.points[p].x());
    double m0 = 0;
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const double kw = wavenumber(grid[k], c.hydro.environment);
      m0 += tw[k] * s(grid[k]) * alpha * alpha * std::norm(maccamy_fuchs_elevation(kw, c.a, r, theta));
    }
    const AirGapRow& gap = field.air_gaps[p];
    std::printf("%s: air-gap sigma %.5f m, MacCamy-Fuchs %.5f m, incident only %.5f m (computed %.5f)\n", gap.name.c_str(),
                gap.relative_sigma, std::sqrt(m0), std::sqrt(m0_incident), incident.air_gaps[p].relative_sigma);
    // 1%: the BEM's elevation at 40 × 10 panels is a few tenths of a percent low near the wall
    // (field_points_test), and the scattered ratio is interpolated linearly between solved
    // frequencies 0.25 rad/s apart (measured: upwave −0.64%, abeam +0.05%, far −0.2%); a 2% error
    // in the crest would fail.
    EXPECT_NEAR(gap.relative_sigma / std::sqrt(m0), 1.0, 1e-2) << gap.name;
    EXPECT_TRUE(gap.field_point);
    EXPECT_NEAR(incident.air_gaps[p].relative_sigma / std::sqrt(m0_incident), 1.0, 1e-6);  // a fixed body: α η_I alone
    EXPECT_FALSE(incident.air_gaps[p].field_point);
    EXPECT_NEAR(gap.minimum_air_gap, gap.clearance - gap.static_set_down - gap.dynamic_set_down - gap.relative_extreme, 1e-12);
  }
  // Upwave the crest is amplified (|η/A| ≈ 1.6 at ka ≈ 0.65); far away (kr ≈ 100) the scattered
  // wave has decayed like 1/√(kr) to a few % per frequency, and its phase varies over the spectrum:
  // the air-gap σ is within 1% of the incident wave's.
  EXPECT_GT(field.air_gaps[0].relative_sigma, 1.3 * incident.air_gaps[0].relative_sigma);
  EXPECT_NEAR(field.air_gaps[2].relative_sigma / incident.air_gaps[2].relative_sigma, 1.0, 0.01);
  EXPECT_LT(field.air_gaps[0].minimum_air_gap, incident.air_gaps[0].minimum_air_gap);
  for (std::size_t f = 0; f < c.hydro.frequencies.size(); ++f) {
    const double kw = c.hydro.frequencies[f].wavenumber;
    for (std::size_t p = 0; p < c.points.size(); ++p) {
      const double r = std::hypot(c.points[p].x(), c.points[p].y()), theta = std::atan2(c.points[p].y(), c.points[p].x());
      // 0.01: the pointwise BEM error at this mesh (field_points_test: within 0.02 at ka = 1).
      EXPECT_NEAR(c.surface.amplification(p, f, 0), std::abs(maccamy_fuchs_elevation(kw, c.a, r, theta)), 0.01) << p;
    }
    const double far = std::abs(maccamy_fuchs_elevation(kw, c.a, std::hypot(150.0, 40.0), std::atan2(40.0, -150.0)));
    EXPECT_NEAR(far, 1.0, 0.07);  // scattered amplitude ~ √(2/(π kr)) |J_n'/H_n'| at kr ≈ 100
  }

  // The radiated part (in this test: the BEM solve is its cost): at a solved frequency the
  // interpolated total elevation for motions ξ is the BEM's −(iω/g)(φ_D + Σ iω ξ_j φ_j)
  // (bem::field_point_response) to round-off, which also checks that motion's incident phase
  // e^{−ik(x cos β + y sin β)} is the BEM's (the scattered ratio is put back on it).
  Vec6c xi;
  xi << cdouble(0.3, -0.1), cdouble(0.05, 0.02), cdouble(-0.2, 0.4), cdouble(0.01, 0.0), cdouble(0.0, -0.03), cdouble(0.02, 0.01);
  for (std::size_t f = 0; f < c.fields.size(); ++f) {
    const double omega = c.hydro.frequencies[f].omega;
    const bem::FieldPointResponse r = bem::field_point_response(c.fields[f], omega, c.points, c.hydro.environment, {xi});
    for (std::size_t p = 0; p < c.points.size(); ++p) {
      const cdouble ours = c.surface.elevation(p, omega, 0.0, xi);
      const cdouble bem = r.elevation_floating(static_cast<Eigen::Index>(p), 0);
      EXPECT_LT(std::abs(ours - bem), 1e-9 * std::abs(bem)) << "omega " << omega << " point " << p;
    }
  }
}

}  // namespace
