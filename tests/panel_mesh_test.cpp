// Panel geometry checks: make_panel on known quads and triangles, Gauss rules, mirroring.
#include "mesher/panel_mesh.hpp"

#include "mesher/mesh_checks.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tethys {
namespace {

// Geometry of a few vertices: only rounding error is expected.
constexpr double kRoundoff = 1e-12;

// ∫∫ x^2 dA of a simple polygon in the z = 0 plane, counter-clockwise (Green's theorem:
// ∫∫ x^2 dA = ∮ x^3/3 dy, exact per straight edge).
double polygon_x2_integral(const std::vector<Vec3>& v) {
  double sum = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3& a = v[i];
    const Vec3& b = v[(i + 1) % v.size()];
    sum += (a.x() * b.y() - b.x() * a.y()) * (a.x() * a.x() + a.x() * b.x() + b.x() * b.x());
  }
  return sum / 12.0;
}

TEST(PanelMesh, UnitSquareQuad) {
  const Panel p = make_panel({{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}});
  EXPECT_EQ(p.vertex_count, 4);
  EXPECT_NEAR(p.area, 2.0, kRoundoff);
  EXPECT_TRUE(p.centroid.isApprox(Vec3(1.0, 0.5, 0.0), kRoundoff)) << p.centroid.transpose();
  EXPECT_TRUE(p.normal.isApprox(Vec3(0, 0, 1), kRoundoff)) << p.normal.transpose();
  EXPECT_NEAR(p.diameter, std::sqrt(5.0), kRoundoff);
}

TEST(PanelMesh, TriangleAreaCentroidNormal) {
  // Right triangle in the x = 1 plane, counter-clockwise seen from +x: normal +x.
  const Panel p = make_panel({{1, 0, 0}, {1, 3, 0}, {1, 0, 3}});
  EXPECT_EQ(p.vertex_count, 3);
  EXPECT_NEAR(p.area, 4.5, kRoundoff);
  EXPECT_TRUE(p.centroid.isApprox(Vec3(1, 1, 1), kRoundoff)) << p.centroid.transpose();
  EXPECT_TRUE(p.normal.isApprox(Vec3(1, 0, 0), kRoundoff)) << p.normal.transpose();
}

TEST(PanelMesh, QuadWithRepeatedVertexIsTriangle) {
  // GDF writes triangles as quads with a repeated vertex.
  const Panel p = make_panel({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 1, 0}});
  EXPECT_EQ(p.vertex_count, 3);
  EXPECT_NEAR(p.area, 0.5, kRoundoff);
  EXPECT_THROW((void)make_panel({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 0, 0}}), std::invalid_argument);
}

TEST(PanelMesh, NonPlanarQuadIsProjectedOnMeanPlane) {
  // Corner 2 lifted by h: the panel becomes the projection on the plane normal to the diagonals'
  // cross product, whose area is |(v2 - v0) x (v3 - v1)| / 2 = sqrt(4 + 2 h^2) / 2.
  const double h = 0.3;
  const Panel p = make_panel({{0, 0, 0}, {1, 0, 0}, {1, 1, h}, {0, 1, 0}});
  const Vec3 expected_normal = Vec3(-h, -h, 2).normalized();
  EXPECT_TRUE(p.normal.isApprox(expected_normal, kRoundoff)) << p.normal.transpose();
  EXPECT_NEAR(p.area, 0.5 * std::sqrt(4 + 2 * h * h), kRoundoff);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(p.normal.dot(p.vertices[k] - p.centroid), 0.0, kRoundoff) << "vertex " << k;
}

TEST(PanelMesh, QuadratureWeightsSumToArea) {
  const Panel quad = make_panel({{0, 0, -1}, {3, 0, -1}, {2.5, 1.5, -1}, {0.5, 1, -1}});
  const Panel tri = make_panel({{0, 0, -1}, {2, 0.5, -1}, {0.7, 1.9, -1}});
  for (const Panel* p : {&quad, &tri}) {
    for (int order = 1; order <= 4; ++order) {
      double sum = 0;
      for (const QuadraturePoint& q : quadrature_points(*p, order)) sum += q.weight;
      EXPECT_NEAR(sum, p->area, kRoundoff * p->area) << "order " << order << ", " << p->vertex_count << " vertices";
    }
  }
}

TEST(PanelMesh, QuadratureIntegratesXSquaredExactlyAtOrder2) {
  // x^2 times the (linear) Jacobian of the bilinear or collapsed map is at most cubic per
  // variable, which the 2-point Gauss rule integrates exactly: only rounding error remains.
  const std::vector<Vec3> quad_v{{0, 0, 0}, {3, 0, 0}, {2.5, 1.5, 0}, {0.5, 1, 0}};
  const std::vector<Vec3> tri_v{{0.2, 0, 0}, {2, 0.5, 0}, {0.7, 1.9, 0}};
  for (const auto* v : {&quad_v, &tri_v}) {
    const Panel p = make_panel(*v);
    double integral = 0;
    for (const QuadraturePoint& q : quadrature_points(p, 2)) integral += q.weight * q.point.x() * q.point.x();
    const double exact = polygon_x2_integral(*v);
    EXPECT_NEAR(integral, exact, kRoundoff * exact) << v->size() << " vertices: Gauss " << integral << " exact " << exact;
  }
}

TEST(PanelMesh, MirroredKeepsNormalsOutwardAndOwnership) {
  // Half a box (x >= 0 walls) mirrored about x = 0 must give the full box: same volume, every
  // mirrored normal still outward, member ids and kinds carried along.
  PanelMesh box = make_box(4, 2, 1, 4, 2, 2);
  PanelMesh half;
  for (std::size_t i = 0; i < box.size(); ++i) {
    if (box.panels[i].centroid.x() > 0) half.add(box.panels[i], MemberId{7}, PanelKind::hull);
  }
  half.add(make_panel({{0.5, -1, 0}, {1.5, -1, 0}, {1.5, 1, 0}, {0.5, 1, 0}}), MemberId{8}, PanelKind::lid);
  PanelMesh full = half;
  append(full, mirrored(half, 0));
  ASSERT_EQ(full.size(), 2 * half.size());
  EXPECT_NEAR(divergence_volumes(full).z(), 8.0, 1e-12 * 8.0);
  const std::size_t n = half.size();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(full.member[n + i], half.member[i]);
    EXPECT_EQ(full.kind[n + i], half.kind[i]);
    Vec3 expected = half.panels[i].normal;
    expected.x() = -expected.x();
    EXPECT_TRUE(full.panels[n + i].normal.isApprox(expected, kRoundoff)) << "panel " << n + i;
  }
}

}  // namespace
}  // namespace tethys
