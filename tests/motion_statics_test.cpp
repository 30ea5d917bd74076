// Static offset of a TLP: equilibrium at rest, the exact pendulum with set-down and the buoyancy it
// adds under a horizontal load, current drag on a Morison element against its integral.
#include "motion/statics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace {

using namespace tethys;
using namespace tethys::motion;

constexpr double rho = 1025, g = 9.80665;

/// A TLP with four vertical tethers whose tops lie at the reference point's level (z = −30), so a
/// horizontal load at the reference point gives no pitch: the offset is a pure pendulum.
struct Tlp {
  MotionModel model;
  bem::Hydrostatics hydro;
  double tether_length{300}, ea{1e10}, t0{1e7}, waterplane{1000};
};

Tlp make_tlp() {
  Tlp t;
  t.model.reference_point = Vec3(0, 0, -30);
  t.hydro.volume = 50000;
  t.hydro.centre_of_buoyancy = Vec3(0, 0, -15);
  t.hydro.waterplane_area = t.waterplane;
  t.hydro.stiffness = Mat6::Zero();
  t.hydro.stiffness(2, 2) = rho * g * t.waterplane;
  t.hydro.stiffness(3, 3) = t.hydro.stiffness(4, 4) = rho * g * (1e6 + t.hydro.volume * 15.0);
  const double mass = rho * t.hydro.volume - 4 * t.t0 / g;  // buoyancy = weight + pretension
  t.model.mass = MassProperties::from_radii_of_gyration(mass, Vec3(0, 0, -10), Vec3(30, 30, 35));
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      Tether k;
      k.top = Vec3(sx * 30, sy * 30, -30);
      k.bottom = Vec3(sx * 30, sy * 30, -30 - t.tether_length);
      k.axial_stiffness = t.ea;
      k.pretension = t.t0;
      t.model.tethers.push_back(k);
    }
  }
  return t;
}

TEST(MotionStatics, BalancedTlpStaysAtItsMeanPosition) {
  const Tlp t = make_tlp();
  const StaticResult r = solve_static_offset(t.model, t.hydro, bem::Environment{rho, g});
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.offset.norm(), 1e-9);
  for (const TetherState& s : r.tethers) EXPECT_NEAR(s.tension, t.t0, 1e-3);
}

// Pendulum with elastic tethers and the buoyancy of the set-down (closed form solved here by
// bisection): 4T sin θ = F, 4T cos θ = ρgV − mg + ρg A_wp s, l = L0 (1 + T/EA), s = l0 − l cos θ,
// x = l sin θ. Tolerance: Newton converges to 1e-10 of the force scale; the bisection to 1e-14 rad.
TEST(MotionStatics, HorizontalLoadGivesTheExactPendulumWithSetDownBuoyancy) {
  const Tlp t = make_tlp();
  const double force = 2e6;
  StaticLoads loads;
  loads.wind(0) = force / 1.3;
  loads.load_factor = 1.3;  // ULS factor on the environmental loads
  const StaticResult r = solve_static_offset(t.model, t.hydro, bem::Environment{rho, g}, loads);
  ASSERT_TRUE(r.converged) << "residual " << r.residual.transpose();

  const double l0 = t.tether_length, L0 = l0 / (1 + t.t0 / t.ea);
  const double net = rho * g * t.hydro.volume - t.model.mass.mass * g;
  auto vertical_gap = [&](double theta) {
    const double tension = force / (4 * std::sin(theta));
    const double l = L0 * (1 + tension / t.ea), s = l0 - l * std::cos(theta);
    return 4 * tension * std::cos(theta) - (net + rho * g * t.waterplane * s);
  };
  double lo = 1e-4, hi = 0.5;  // gap > 0 at lo (tension huge), < 0 at hi
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (vertical_gap(mid) > 0 ? lo : hi) = mid;
  }
  const double theta = 0.5 * (lo + hi), tension = force / (4 * std::sin(theta));
  const double l = L0 * (1 + tension / t.ea), x = l * std::sin(theta), s = l0 - l * std::cos(theta);
  std::printf("offset %.6f m (closed form %.6f), set-down %.6f m (%.6f), tension %.6e N (%.6e), %d iterations\n",
              r.offset(0), x, r.set_down, s, r.tethers[0].tension, tension, r.iterations);
  EXPECT_NEAR(r.offset(0), x, 1e-7 * x);
  EXPECT_NEAR(r.set_down, s, 1e-7 * x);
  EXPECT_NEAR(r.tethers[0].tension, tension, 1e-7 * tension);
  EXPECT_LT(r.offset.tail<3>().norm(), 1e-9) << "no rotation for a load at the tethers' level";
  EXPECT_LT(r.iterations, 15);
  // The tangent at the offset is the one the dynamics uses; its surge term is Σ T/l cos-projected.
  EXPECT_GT(r.tangent_stiffness(0, 0), 0);
}

// Current drag on a vertical Morison element through the reference point with a linear profile
// U = U0 (1 + z/H): F = ½ρ Cd D U0² H/3 and M_y = −½ρ Cd D U0² H²/12 (about z = 0). Gauss–Legendre
// with 10 points integrates these polynomials exactly.
TEST(MotionStatics, CurrentDragMatchesItsIntegral) {
  MorisonElement e;
  e.name = "column";
  e.end_a = Vec3(0, 0, -40);
  e.end_b = Vec3(0, 0, 10);  // the part above z = 0 is dropped
  e.diameter = 8;
  e.drag_coefficient = 0.7;
  const double u0 = 1.5, h = 40;
  CurrentProfile current;
  current.points = {{0.0, u0, 0.0}, {-h, 0.0, 0.0}};
  const auto strips = morison_strips({e}, Pose{}, Vec3::Zero(), rho);
  const Vec6 q = current_drag_force(strips, current, Vec3::Zero());
  const double c = 0.5 * rho * e.drag_coefficient * e.diameter * u0 * u0;
  EXPECT_NEAR(q(0), c * h / 3, 1e-10 * c * h);
  EXPECT_NEAR(q(4), -c * h * h / 12, 1e-10 * c * h * h);
  EXPECT_NEAR(q(1), 0, 1e-9 * c);
}

}  // namespace
