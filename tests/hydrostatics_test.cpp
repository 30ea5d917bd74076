// Physics checks of the hydrostatics: boxes, a wedge and polygonal cylinders built by hand, against
// their exact volumes, centres of buoyancy, waterplane moments and WAMIT restoring coefficients.
#include "bem/hydrostatics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tethys::bem {
namespace {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

// Adds a flat rectangle corner + [0,1]u + [0,1]v cut into nu x nv quads; normal along u × v.
void add_rectangle(PanelMesh& mesh, const Vec3& corner, const Vec3& u, const Vec3& v, int nu, int nv,
                   PanelKind kind = PanelKind::hull) {
  for (int i = 0; i < nu; ++i) {
    for (int j = 0; j < nv; ++j) {
      const Vec3 p = corner + (double(i) / nu) * u + (double(j) / nv) * v;
      const Vec3 du = u / nu, dv = v / nv;
      mesh.add(make_panel({p, p + du, p + du + dv, p + dv}), MemberId{0}, kind);
    }
  }
}

// Box [x0 ± L/2] x [y0 ± B/2] x [-T, 0], open at z = 0, normals out of the body.
PanelMesh box(double length, double beam, double draft, double x0 = 0, double y0 = 0) {
  PanelMesh mesh;
  const Vec3 c(x0 - length / 2, y0 - beam / 2, -draft);  // lowest corner
  const Vec3 ex(length, 0, 0), ey(0, beam, 0), ez(0, 0, draft);
  add_rectangle(mesh, c, ey, ex, 4, 5);            // bottom, -z
  add_rectangle(mesh, c + ex, ey, ez, 3, 2);       // x+, +x
  add_rectangle(mesh, c, ez, ey, 2, 3);            // x-, -x
  add_rectangle(mesh, c + ey, ez, ex, 2, 4);       // y+, +y
  add_rectangle(mesh, c, ex, ez, 4, 2);            // y-, -y
  return mesh;
}

// Expects |got - want| ≤ 1e-12 of the largest entry: the panel integrals are exact, so only
// rounding of sums over O(100) panels remains.
void expect_matrix_near(const Mat6& got, const Mat6& want) {
  const double scale = want.cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(got(i, j), want(i, j), 1e-12 * scale) << "C" << i + 1 << j + 1;
    }
  }
}

// The WAMIT §3.1 buoyancy restoring of a body with waterplane area a, first moments (sx, sy),
// second moments (ixx = ∫∫y^2, iyy = ∫∫x^2, ixy), volume v and buoyancy centre b - x_ref.
Mat6 wamit_restoring(double a, double sx, double sy, double ixx, double iyy, double ixy, double v, const Vec3& b) {
  const double rg = kRho * kG;
  Mat6 c = Mat6::Zero();
  c(2, 2) = rg * a;
  c(2, 3) = c(3, 2) = rg * sy;
  c(2, 4) = c(4, 2) = -rg * sx;
  c(3, 3) = rg * (ixx + v * b.z());
  c(4, 4) = rg * (iyy + v * b.z());
  c(3, 4) = c(4, 3) = -rg * ixy;
  c(3, 5) = -rg * v * b.x();
  c(4, 5) = -rg * v * b.y();
  return c;
}

TEST(HydrostaticsBox, CentredBoxIsExact) {
  const double l = 12.0, b = 5.0, t = 3.5;
  const Hydrostatics h = compute_hydrostatics(box(l, b, t), kRho, kG, Vec3::Zero());
  const double v = l * b * t, rg = kRho * kG;
  EXPECT_NEAR(h.volume, v, 1e-12 * v);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(h.volume_xyz[c], v, 1e-12 * v) << "estimate " << c;
  EXPECT_NEAR((h.centre_of_buoyancy - Vec3(0, 0, -t / 2)).norm(), 0.0, 1e-12 * l);
  EXPECT_NEAR(h.waterplane_area, l * b, 1e-12 * l * b);
  EXPECT_NEAR(h.waterplane_centre.norm(), 0.0, 1e-12 * l);
  EXPECT_NEAR(h.waterplane_ixx, l * b * b * b / 12, 1e-12 * l * b * b * b);
  EXPECT_NEAR(h.waterplane_iyy, b * l * l * l / 12, 1e-12 * b * l * l * l);
  EXPECT_NEAR(h.waterplane_ixy, 0.0, 1e-12 * b * l * l * l);
  EXPECT_NEAR(h.stiffness(2, 2), rg * l * b, 1e-12 * rg * l * b);
  EXPECT_NEAR(h.stiffness(3, 3), rg * (l * b * b * b / 12 - v * t / 2), 1e-12 * rg * l * l * l * b);
  EXPECT_NEAR(h.stiffness(4, 4), rg * (b * l * l * l / 12 - v * t / 2), 1e-12 * rg * l * l * l * b);
  expect_matrix_near(h.stiffness, wamit_restoring(l * b, 0, 0, l * b * b * b / 12, b * l * l * l / 12, 0, v,
                                                  Vec3(0, 0, -t / 2)));
}

TEST(HydrostaticsBox, OffsetBoxCouplesHeavePitchAndRollYaw) {
  // A box centred at (x0, y0): ∫∫x dA = A x0 gives C35 = -ρg A x0, V x_B gives C46 = -ρg V x0, etc.
  const double l = 8.0, b = 6.0, t = 2.0, x0 = 11.0, y0 = -4.0;
  const Hydrostatics h = compute_hydrostatics(box(l, b, t, x0, y0), kRho, kG, Vec3::Zero());
  const double a = l * b, v = a * t;
  EXPECT_NEAR((h.centre_of_buoyancy - Vec3(x0, y0, -t / 2)).norm(), 0.0, 1e-12 * x0);
  EXPECT_NEAR((h.waterplane_centre - Vec3(x0, y0, 0)).norm(), 0.0, 1e-12 * x0);
  const Mat6 want = wamit_restoring(a, a * x0, a * y0, l * b * b * b / 12 + a * y0 * y0,
                                    b * l * l * l / 12 + a * x0 * x0, a * x0 * y0, v, Vec3(x0, y0, -t / 2));
  expect_matrix_near(h.stiffness, want);
  // A heave ξ3 > 0 loses buoyancy ρg A ξ3 at x0 > 0, a pitch moment +ρg A x0 ξ3 = -C53 ξ3.
  EXPECT_LT(h.stiffness(4, 2), 0.0);
  EXPECT_NEAR(h.stiffness(3, 5), -kRho * kG * v * x0, 1e-12 * kRho * kG * v * x0);
  EXPECT_EQ(h.stiffness(5, 3), 0.0);  // WAMIT's C(6,4) is 0: the matrix is not symmetric there
}

TEST(HydrostaticsBox, ReferencePointShift) {
  // About x_ref every x, y, z_B above becomes x - x_ref, ...; the waterplane stays at z = 0 and
  // the centre of buoyancy stays where it is (global axes).
  const double l = 8.0, b = 6.0, t = 2.0, x0 = 3.0, y0 = 1.5;
  const Vec3 ref(-2.0, 4.0, -1.25);
  const PanelMesh mesh = box(l, b, t, x0, y0);
  const Hydrostatics h = compute_hydrostatics(mesh, kRho, kG, ref);
  const double a = l * b, v = a * t, dx = x0 - ref.x(), dy = y0 - ref.y();
  EXPECT_NEAR((h.centre_of_buoyancy - Vec3(x0, y0, -t / 2)).norm(), 0.0, 1e-12 * l);
  EXPECT_NEAR((h.waterplane_centre - Vec3(x0, y0, 0)).norm(), 0.0, 1e-12 * l);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(h.volume_xyz[c], v, 1e-12 * v) << "estimate " << c;
  EXPECT_NEAR(h.waterplane_ixx, l * b * b * b / 12 + a * dy * dy, 1e-12 * l * l * l * b);
  const Mat6 want = wamit_restoring(a, a * dx, a * dy, l * b * b * b / 12 + a * dy * dy,
                                    b * l * l * l / 12 + a * dx * dx, a * dx * dy, v,
                                    Vec3(dx, dy, -t / 2 - ref.z()));
  expect_matrix_near(h.stiffness, want);
  // A horizontal shift of the reference is the same as the opposite shift of the body.
  const Hydrostatics moved = compute_hydrostatics(box(l, b, t, dx, dy), kRho, kG, Vec3(0, 0, ref.z()));
  expect_matrix_near(h.stiffness, moved.stiffness);
}

TEST(HydrostaticsBox, LidPanelsAreIgnored) {
  PanelMesh mesh = box(4.0, 3.0, 1.0);
  const Hydrostatics open = compute_hydrostatics(mesh, kRho, kG, Vec3(0.5, 0.2, 0));
  add_rectangle(mesh, Vec3(-2, -1.5, 0), Vec3(4, 0, 0), Vec3(0, 3, 0), 2, 2, PanelKind::lid);
  const Hydrostatics lidded = compute_hydrostatics(mesh, kRho, kG, Vec3(0.5, 0.2, 0));
  EXPECT_EQ(open.volume, lidded.volume);
  EXPECT_EQ(open.stiffness, lidded.stiffness);
}

TEST(HydrostaticsWedge, SlopedSidesAndTriangles) {
  // Prism along y with an apex-down triangular section (beam b at z = 0, apex at z = -T): sloped
  // quads and triangular ends. V = b T L/2, z_B = -T/3, A_wp = b L.
  const double b = 4.0, t = 3.0, l = 10.0;
  PanelMesh mesh;
  mesh.add(make_panel({Vec3(b / 2, -l / 2, 0), Vec3(0, -l / 2, -t), Vec3(0, l / 2, -t), Vec3(b / 2, l / 2, 0)}));
  mesh.add(make_panel({Vec3(-b / 2, l / 2, 0), Vec3(0, l / 2, -t), Vec3(0, -l / 2, -t), Vec3(-b / 2, -l / 2, 0)}));
  mesh.add(make_panel({Vec3(-b / 2, -l / 2, 0), Vec3(0, -l / 2, -t), Vec3(b / 2, -l / 2, 0)}));
  mesh.add(make_panel({Vec3(b / 2, l / 2, 0), Vec3(0, l / 2, -t), Vec3(-b / 2, l / 2, 0)}));
  const Hydrostatics h = compute_hydrostatics(mesh, kRho, kG, Vec3::Zero());
  const double v = b * t * l / 2, a = b * l;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(h.volume_xyz[c], v, 1e-12 * v) << "estimate " << c;
  EXPECT_NEAR((h.centre_of_buoyancy - Vec3(0, 0, -t / 3)).norm(), 0.0, 1e-12 * t);
  const Mat6 want = wamit_restoring(a, 0, 0, b * l * l * l / 12, l * b * b * b / 12, 0, v, Vec3(0, 0, -t / 3));
  expect_matrix_near(h.stiffness, want);
}

// Vertical prism on a regular n-gon of circumradius r centred at (xc, yc), draft t, with the
// sides cut into `rows` quads and the bottom a fan of triangles from the centre.
PanelMesh polygonal_cylinder(int n, double r, double t, int rows, double xc, double yc) {
  PanelMesh mesh;
  const auto rim = [&](int i, double z) {
    const double th = 2 * std::numbers::pi * i / n;
    return Vec3(xc + r * std::cos(th), yc + r * std::sin(th), z);
  };
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < rows; ++k) {
      const double z1 = -t * k / rows, z2 = -t * (k + 1) / rows;
      mesh.add(make_panel({rim(i, z1), rim(i, z2), rim(i + 1, z2), rim(i + 1, z1)}));
    }
    mesh.add(make_panel({Vec3(xc, yc, -t), rim(i + 1, -t), rim(i, -t)}));
  }
  return mesh;
}

TEST(HydrostaticsCylinder, PolygonalCylinderMatchesPolygon) {
  // Regular n-gon, θ = 2π/n: A = n r^2 sin θ / 2, and its second moment about any centroidal axis
  // I = n r^4 sin θ (2 + cos θ)/24 (sum of the n centre triangles' polar moments, halved).
  const double r = 7.0, t = 20.0, xc = 2.0, yc = -3.0;
  for (int n : {6, 24, 64}) {
    const Hydrostatics h = compute_hydrostatics(polygonal_cylinder(n, r, t, 3, xc, yc), kRho, kG, Vec3::Zero());
    const double th = 2 * std::numbers::pi / n;
    const double a = 0.5 * n * r * r * std::sin(th), i0 = n * std::pow(r, 4) * std::sin(th) * (2 + std::cos(th)) / 24;
    const double v = a * t;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(h.volume_xyz[c], v, 1e-12 * v) << "n = " << n << ", estimate " << c;
    EXPECT_NEAR(h.waterplane_area, a, 1e-12 * a) << "n = " << n;
    EXPECT_NEAR(h.waterplane_ixy, a * xc * yc, 1e-12 * i0);
    const Mat6 want = wamit_restoring(a, a * xc, a * yc, i0 + a * yc * yc, i0 + a * xc * xc, a * xc * yc, v,
                                      Vec3(xc, yc, -t / 2));
    expect_matrix_near(h.stiffness, want);
  }
}

TEST(HydrostaticsCylinder, ConvergesToCircle) {
  // The polygon's area error against the circle falls like (2π/n)^2/6: quadratic convergence.
  const double r = 7.0, t = 20.0, exact = std::numbers::pi * r * r * t;
  double previous = 0;
  for (int n : {16, 32, 64, 128}) {
    const double v = compute_hydrostatics(polygonal_cylinder(n, r, t, 1, 0, 0), kRho, kG, Vec3::Zero()).volume;
    const double error = (exact - v) / exact;
    const double th = 2 * std::numbers::pi / n;
    EXPECT_NEAR(error, 1 - std::sin(th) / th, 1e-12) << "n = " << n;
    if (previous != 0) {
      EXPECT_NEAR(previous / error, 4.0, 0.05) << "n = " << n;
    }
    previous = error;
  }
}

}  // namespace
}  // namespace tethys::bem
