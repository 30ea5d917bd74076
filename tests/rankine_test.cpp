// Physics checks of the exact Rankine panel integrals: brute-force Gauss quadrature, closed forms
// on a square, Gauss's solid-angle theorem on a closed cube, finite differences, free-surface image.
#include "bem/rankine.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <vector>

namespace tethys::bem {
namespace {

using Vec5 = Eigen::Matrix<double, 5, 1>;  // S, ∇S (3), D

// Gauss-Legendre nodes and weights on [0, 1] by Newton iteration on P_n.
void gauss_legendre01(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1);
      const double dt = p1 / dp;
      t -= dt;
      if (std::abs(dt) < 1e-16) break;
    }
    x[i] = 0.5 * (1 - t);
    w[i] = 1.0 / ((1 - t * t) * dp * dp);  // = 2/((1-t^2) P_n'^2) on [-1,1], halved
  }
}

// ∫ f(ξ) dS over a flat panel: the parameter square of the bilinear map (quad) or of the map
// collapsed at v_0 (triangle) is cut into `cells` x `cells` squares with an order x order Gauss rule.
template <class F>
Vec5 integrate(const Panel& p, int cells, int order, F f) {
  std::vector<double> gx, gw;
  gauss_legendre01(order, gx, gw);
  const auto& v = p.vertices;
  Vec5 sum = Vec5::Zero();
  const double h = 1.0 / cells;
  for (int i = 0; i < cells; ++i) {
    for (int j = 0; j < cells; ++j) {
      for (int a = 0; a < order; ++a) {
        for (int b = 0; b < order; ++b) {
          const double u = (i + gx[a]) * h, s = (j + gx[b]) * h;
          Vec3 point, du, ds;
          if (p.vertex_count == 4) {
            point = (1 - u) * (1 - s) * v[0] + u * (1 - s) * v[1] + u * s * v[2] + (1 - u) * s * v[3];
            du = (1 - s) * (v[1] - v[0]) + s * (v[2] - v[3]);
            ds = (1 - u) * (v[3] - v[0]) + u * (v[2] - v[1]);
          } else {
            point = v[0] + u * (v[1] - v[0]) + u * s * (v[2] - v[1]);
            du = (v[1] - v[0]) + s * (v[2] - v[1]);
            ds = u * (v[2] - v[1]);
          }
          sum += f(point) * (gw[a] * gw[b] * h * h * du.cross(ds).norm());
        }
      }
    }
  }
  return sum;
}

// The integrands of S, ∇S and D for a panel of normal n seen from x.
Vec5 kernels(const Vec3& x, const Vec3& xi, const Vec3& n) {
  const Vec3 d = x - xi;
  const double r = d.norm();
  const double r3 = r * r * r;
  Vec5 k;
  k << 1.0 / r, -d.x() / r3, -d.y() / r3, -d.z() / r3, n.dot(d) / r3;
  return k;
}

Vec5 as_vec5(const RankineIntegrals& r) {
  Vec5 k;
  k << r.source, r.source_gradient.x(), r.source_gradient.y(), r.source_gradient.z(), r.dipole;
  return k;
}

// A tilted, irregular convex quadrilateral and a tilted triangle, away from the origin.
Eigen::Matrix3d tilt() {
  return (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(0.3, Vec3::UnitX())).toRotationMatrix();
}
Panel tilted_quad() {
  const Eigen::Matrix3d q = tilt();
  const Vec3 o(3.0, -1.0, -2.0);
  return make_panel({o + q * Vec3(0, 0, 0), o + q * Vec3(1.3, 0.1, 0), o + q * Vec3(1.1, 0.9, 0),
                     o + q * Vec3(-0.2, 0.7, 0)});
}
Panel tilted_triangle() {
  const Eigen::Matrix3d q = tilt();
  const Vec3 o(-1.0, 2.0, -0.5);
  return make_panel({o + q * Vec3(0, 0, 0), o + q * Vec3(1.2, -0.1, 0), o + q * Vec3(0.3, 0.8, 0)});
}

// Compares S to |S| and ∇S, D to |∇S_ref| (D and ∇S are both dimensionless, ~ area/r^2 far away;
// D is exactly 0 for points in the panel's plane, so it needs a scale of its own).
void expect_close(const Vec5& got, const Vec5& want, double tolerance, const std::string& where) {
  const double gradient_scale = std::max(want.segment<3>(1).norm(), std::abs(want[4]));
  EXPECT_NEAR(got[0], want[0], tolerance * std::abs(want[0])) << where << " source";
  for (int c = 1; c < 4; ++c) EXPECT_NEAR(got[c], want[c], tolerance * gradient_scale) << where << " gradient " << c;
  EXPECT_NEAR(got[4], want[4], tolerance * gradient_scale) << where << " dipole";
}

// Field points at 0.1, 0.5, 2 and 10 diameters: above and below the centroid, above an off-centre
// point, beside an edge (in the plane and obliquely), beyond a vertex (in the plane).
void check_against_quadrature(const Panel& p) {
  const Vec3 n = p.normal;
  const Vec3 mid = 0.5 * (p.vertices[0] + p.vertices[1]);
  const Vec3 out = (p.vertices[1] - p.vertices[0]).cross(n).normalized();  // outward in-plane normal of edge 0
  const Vec3 corner = (p.vertices[0] - p.centroid).normalized();
  const Vec3 off_centre = 0.7 * p.centroid + 0.3 * p.vertices[2];
  const PanelEdges edges = make_panel_edges(p);
  for (double f : {0.1, 0.5, 2.0, 10.0, 100.0, 1000.0}) {
    const double d = f * p.diameter;
    const std::vector<Vec3> points = {p.centroid + d * n,   p.centroid - d * n,
                                      off_centre + d * n,   mid + d * out,
                                      mid + d * (out + n).normalized(), mid + d * (out - n).normalized(),
                                      p.vertices[0] + d * corner};
    // Tolerance, measured: the order-4 rule on 64 x 64 cells has converged to rounding already at
    // 0.1 D (64, 128 and 256 cells agree to 1e-13; cells of D/64 are 6x smaller than the distance,
    // and the Gauss error falls like (h/2d)^8 with a small constant). The closed form loses about
    // log10(r/D) digits to the cancellation in Σ d_k L_k - z Ω (2e-14 at 0.1..10 D, 8e-13 at
    // 1000 D). 1e-11 leaves an order of magnitude for other compilers and -march=native.
    const double tolerance = 1e-11;
    const int cells = 64;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3& x = points[i];
      const Vec5 want = integrate(p, cells, 4, [&](const Vec3& xi) { return kernels(x, xi, n); });
      const Vec5 got = as_vec5(rankine_integrals(edges, x));
      expect_close(got, want, tolerance, "distance " + std::to_string(f) + " D, point " + std::to_string(i));
      // The three overloads agree exactly.
      EXPECT_EQ(as_vec5(rankine_integrals(p, x)), got);
      EXPECT_EQ(as_vec5(rankine_integrals(p.vertices.data(), p.vertex_count, p.normal, x)), got);
    }
  }
}

TEST(RankineQuadrature, QuadrilateralMatchesGaussQuadrature) { check_against_quadrature(tilted_quad()); }

TEST(RankineQuadrature, TriangleMatchesGaussQuadrature) { check_against_quadrature(tilted_triangle()); }

// Field point at vertex v_0 of a triangle: the collapsed map removes the 1/R singularity there, so
// quadrature is accurate (error ~1e-12 at 64 x 64 cells) and tests the dropped-edge guard.
TEST(RankineSingular, TriangleVertexMatchesCollapsedQuadrature) {
  const Panel p = tilted_triangle();
  const Vec3 x = p.vertices[0];
  const Vec5 want = integrate(p, 64, 4, [&](const Vec3& xi) { return Vec5(1.0 / (x - xi).norm(), 0, 0, 0, 0); });
  const RankineIntegrals got = rankine_integrals(p, x);
  EXPECT_NEAR(got.source, want[0], 1e-10 * want[0]);
  EXPECT_EQ(got.dipole, 0.0);
  EXPECT_NEAR(got.source_gradient.dot(p.normal), 0.0, 1e-12);
  EXPECT_TRUE(got.source_gradient.allFinite());
}

// S over a p x q rectangle seen from one of its corners (in its plane): the sum of
// ∫∫ dx dy / sqrt(x^2 + y^2) over the two triangles cut by the diagonal.
double rectangle_corner_source(double p, double q) {
  const double r = std::hypot(p, q);
  return p * std::log((q + r) / p) + q * std::log((p + r) / q);
}

Panel square(double a) {
  return make_panel({Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(a, a, 0), Vec3(0, a, 0)});
}

TEST(RankineClosedForm, SquareCentre) {
  // S = 4 a ln(1 + √2) at the centre of a square of side a (four a/2 corner squares); the centre
  // lies on the fan diagonal v_0 v_2, which must not upset the solid angle (PV: 0).
  const double a = 1.7;
  const RankineIntegrals r = rankine_integrals(square(a), Vec3(a / 2, a / 2, 0));
  const double want = 4 * a * std::log(1 + std::sqrt(2.0));
  EXPECT_NEAR(r.source, want, 1e-14 * want) << r.source << " vs " << want;
  EXPECT_NEAR(r.source, 4 * rectangle_corner_source(a / 2, a / 2), 1e-14 * want);
  EXPECT_EQ(r.dipole, 0.0);
  EXPECT_NEAR(r.source_gradient.norm(), 0.0, 1e-14);  // symmetry (tangential) and PV (normal)
}

TEST(RankineClosedForm, SquareEdgeAndVertexAreFinite) {
  // Edge midpoint: two a/2 x a corner rectangles; vertex: one a x a. The edge through x has
  // d_k = 0 and its logarithm is dropped; the result must be finite and exact.
  const double a = 2.0;
  const Panel p = square(a);
  const RankineIntegrals edge = rankine_integrals(p, Vec3(a / 2, 0, 0));
  EXPECT_NEAR(edge.source, 2 * rectangle_corner_source(a / 2, a), 1e-14 * a);
  EXPECT_TRUE(edge.source_gradient.allFinite());
  EXPECT_EQ(edge.dipole, 0.0);
  const RankineIntegrals vertex = rankine_integrals(p, Vec3(a, a, 0));
  EXPECT_NEAR(vertex.source, rectangle_corner_source(a, a), 1e-14 * a);
  EXPECT_TRUE(vertex.source_gradient.allFinite());
  // On the line of an edge but beyond the segment nothing is singular: S there from the two
  // corner rectangles' difference, (2a x a) minus (a x a), seen from the far corner.
  const RankineIntegrals beyond = rankine_integrals(p, Vec3(-a, 0, 0));
  EXPECT_NEAR(beyond.source, rectangle_corner_source(2 * a, a) - rectangle_corner_source(a, a), 1e-13 * a);
  // S is continuous across an edge: approaching the midpoint from above and from outside.
  for (const Vec3& step : {Vec3(0, 0, 1), Vec3(0, -1, 0), Vec3(0, -1, -1)}) {
    const RankineIntegrals close = rankine_integrals(p, Vec3(a / 2, 0, 0) + 1e-9 * a * step);
    EXPECT_NEAR(close.source, edge.source, 1e-7 * a);  // S - S_edge = O(h ln h)
  }
}

// A unit cube centred at c, faces counter-clockwise seen from outside (normals out).
std::vector<Panel> cube(const Vec3& c) {
  std::vector<Panel> faces;
  const auto v = [&](double x, double y, double z) { return Vec3(c + 0.5 * Vec3(x, y, z)); };
  faces.push_back(make_panel({v(-1, -1, -1), v(-1, 1, -1), v(1, 1, -1), v(1, -1, -1)}));  // z-
  faces.push_back(make_panel({v(-1, -1, 1), v(1, -1, 1), v(1, 1, 1), v(-1, 1, 1)}));      // z+
  faces.push_back(make_panel({v(-1, -1, -1), v(1, -1, -1), v(1, -1, 1), v(-1, -1, 1)}));  // y-
  faces.push_back(make_panel({v(-1, 1, -1), v(-1, 1, 1), v(1, 1, 1), v(1, 1, -1)}));      // y+
  faces.push_back(make_panel({v(-1, -1, -1), v(-1, -1, 1), v(-1, 1, 1), v(-1, 1, -1)}));  // x-
  faces.push_back(make_panel({v(1, -1, -1), v(1, 1, -1), v(1, 1, 1), v(1, -1, 1)}));      // x+
  return faces;
}

double total_dipole(const std::vector<Panel>& faces, const Vec3& x) {
  double sum = 0;
  for (const Panel& f : faces) sum += rankine_integrals(f, x).dipole;
  return sum;
}

TEST(RankineSolidAngle, ClosedCube) {
  // Gauss: ∫ n·(x - ξ)/|x - ξ|^3 dS = -4π inside a closed surface with outward n, 0 outside;
  // -2π on a face (its own face is the PV 0, the rest see the half space). Rounding only.
  const Vec3 c(0.3, -0.2, -1.0);
  const std::vector<Panel> faces = cube(c);
  for (const Panel& f : faces) ASSERT_NEAR((f.centroid - c).dot(f.normal), 0.5, 1e-15);
  const double pi = std::numbers::pi;
  for (const Vec3& x : {c, Vec3(c + Vec3(0.2, -0.3, 0.45)), Vec3(c + Vec3(-0.49, 0.49, 0.49))}) {
    EXPECT_NEAR(total_dipole(faces, x), -4 * pi, 1e-13) << x.transpose();
  }
  for (const Vec3& x : {Vec3(c + Vec3(0.6, 0, 0)), Vec3(c + Vec3(0.51, 0.51, 0.51)), Vec3(c + Vec3(3, -4, 7)),
                        Vec3(c + Vec3(0.5, 0.8, 0.0))}) {
    EXPECT_NEAR(total_dipole(faces, x), 0.0, 1e-13) << x.transpose();
  }
  EXPECT_NEAR(total_dipole(faces, c + Vec3(0.5, 0.1, -0.2)), -2 * pi, 1e-13);
}

TEST(RankineGradient, MatchesCentralDifferencesOfSource) {
  // Central differences with h = 1e-5 D: truncation (h/d)^2/6 ≤ 2e-9 at d ≥ 0.1 D, rounding
  // ~eps D/h = 2e-11; 1e-7 of |∇S| covers both.
  for (const Panel& p : {tilted_quad(), tilted_triangle()}) {
    const Vec3 n = p.normal;
    const Vec3 out = (p.vertices[1] - p.vertices[0]).cross(n).normalized();
    const Vec3 mid = 0.5 * (p.vertices[0] + p.vertices[1]);
    for (const Vec3& x : {Vec3(p.centroid + 0.1 * p.diameter * n), Vec3(p.centroid - 0.3 * p.diameter * n),
                          Vec3(mid + 0.2 * p.diameter * out), Vec3(mid + 0.3 * p.diameter * (out - n)),
                          Vec3(p.centroid + Vec3(4, -3, 5) * p.diameter)}) {
      const RankineIntegrals r = rankine_integrals(p, x);
      const double h = 1e-5 * p.diameter;
      for (int c = 0; c < 3; ++c) {
        const Vec3 e = h * Vec3::Unit(c);
        const double fd = (rankine_integrals(p, x + e).source - rankine_integrals(p, x - e).source) / (2 * h);
        EXPECT_NEAR(r.source_gradient[c], fd, 1e-7 * r.source_gradient.norm()) << x.transpose() << " component " << c;
      }
    }
  }
}

TEST(RankineGradient, OnPlaneNormalComponentIsPrincipalValue) {
  // Just above/below the panel interior ∂S/∂n → ∓2π; on it, the PV 0 (the solver adds the jump).
  const Panel p = tilted_quad();
  const double eps = 1e-9 * p.diameter;
  const double pi = std::numbers::pi;
  EXPECT_NEAR(rankine_integrals(p, p.centroid).source_gradient.dot(p.normal), 0.0, 1e-13);
  EXPECT_NEAR(rankine_integrals(p, p.centroid + eps * p.normal).source_gradient.dot(p.normal), -2 * pi, 1e-7);
  EXPECT_NEAR(rankine_integrals(p, p.centroid - eps * p.normal).source_gradient.dot(p.normal), 2 * pi, 1e-7);
  EXPECT_NEAR(rankine_integrals(p, p.centroid + eps * p.normal).dipole, 2 * pi, 1e-7);
  EXPECT_EQ(rankine_integrals(p, p.centroid).dipole, 0.0);
}

TEST(RankineReflection, ImagePanelMatchesMirroredQuadrature) {
  // The image ξ' of ξ in z = z0 (free surface z0 = 0, sea bed z0 = -h): ∫ 1/|x - ξ'| dS_ξ over the
  // original panel is the source integral of the reflected panel; the mirrored normal n' gives its
  // dipole. Same tolerance as RankineQuadrature (the image is at least 2 D from x here).
  const Panel p = tilted_quad();  // below z = 0
  ASSERT_LT(p.vertices[0].z(), 0.0);
  for (double z0 : {0.0, -7.5}) {
    const Panel image = reflected_panel(p, z0);
    const auto mirror = [z0](const Vec3& v) { return Vec3(v.x(), v.y(), 2 * z0 - v.z()); };
    const Vec3 n_image(p.normal.x(), p.normal.y(), -p.normal.z());
    // Same geometry as building the image from its reversed mirrored vertices.
    std::vector<Vec3> reversed;
    for (int k = p.vertex_count - 1; k >= 0; --k) reversed.push_back(mirror(p.vertices[k]));
    const Panel rebuilt = make_panel(reversed);
    EXPECT_NEAR((rebuilt.normal - image.normal).norm(), 0.0, 1e-14);
    EXPECT_NEAR((rebuilt.centroid - image.centroid).norm(), 0.0, 1e-13);
    EXPECT_NEAR(rebuilt.area, image.area, 1e-14);
    EXPECT_NEAR((image.normal - n_image).norm(), 0.0, 1e-15);
    for (const Vec3& x : {p.centroid, Vec3(p.vertices[2] + Vec3(0.3, -0.2, -0.4)), Vec3(1.0, 2.0, -3.0)}) {
      const Vec5 want = integrate(p, 64, 4, [&](const Vec3& xi) { return kernels(x, mirror(xi), n_image); });
      const RankineIntegrals got = rankine_integrals(image, x);
      EXPECT_NEAR(got.source, want[0], 1e-11 * want[0]) << "z0 = " << z0 << ", x = " << x.transpose();
      EXPECT_NEAR(got.dipole, want[4], 1e-11 * want.segment<3>(1).norm()) << "z0 = " << z0;
    }
  }
}

}  // namespace
}  // namespace tethys::bem
