// Primitive shape generators checked against closed-form volumes and their own conventions.
#include "mesher/primitive_shapes.hpp"

#include "mesher/mesh_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tethys {
namespace {

using std::numbers::pi;

// The three divergence estimates are exact for flat panels, so they agree to rounding error.
constexpr double kRoundoff = 1e-12;

double hemisphere_volume_error(int n_polar, int n_azimuth) {
  const double exact = 2.0 / 3.0 * pi;
  return (exact - divergence_volumes(make_floating_hemisphere(1.0, n_polar, n_azimuth)).z()) / exact;
}

TEST(Shapes, HemisphereConventions) {
  const PanelMesh mesh = make_floating_hemisphere(2.0, 6, 24);
  EXPECT_EQ(mesh.name, "hemisphere");
  ASSERT_EQ(mesh.size(), 6u * 24u);
  int triangles = 0;
  double z_max = -1;
  for (const Panel& p : mesh.panels) {
    triangles += p.vertex_count == 3;
    // Outward: the normal points away from the centre (the origin) for every panel.
    EXPECT_GT(p.normal.dot(p.centroid), 0.0);
    for (int k = 0; k < p.vertex_count; ++k) {
      z_max = std::max(z_max, p.vertices[k].z());
      EXPECT_NEAR(p.vertices[k].norm(), 2.0, 1e-14 * 2.0) << "vertex off the sphere";
    }
  }
  EXPECT_EQ(triangles, 24);
  EXPECT_EQ(z_max, 0.0) << "waterline vertices must lie exactly at z = 0";
  EXPECT_TRUE(check_mesh(mesh).empty());
}

TEST(Shapes, HemisphereVolumeConvergesQuadratically) {
  // The inscribed polyhedron misses O(h^2) of the volume: doubling both counts should divide the
  // deficit by about 4 (3.5..4.5 allows for the higher-order terms at these coarse meshes).
  double previous = hemisphere_volume_error(4, 16);
  EXPECT_GT(previous, 0.0) << "inscribed panels must give a volume deficit";
  for (int n = 8; n <= 32; n *= 2) {
    const double error = hemisphere_volume_error(n, 4 * n);
    EXPECT_GT(error, 0.0);
    const double ratio = previous / error;
    EXPECT_GT(ratio, 3.5) << "n_polar " << n << ": deficit " << error << ", previous " << previous;
    EXPECT_LT(ratio, 4.5) << "n_polar " << n << ": deficit " << error << ", previous " << previous;
    previous = error;
  }
  // 16 x 64 (the bundled meshes/hemisphere.gdf): the deficit is below 1%.
  EXPECT_LT(hemisphere_volume_error(16, 64), 0.01);
}

TEST(Shapes, HemisphereVolumeEstimatesAgree) {
  const Vec3 v = divergence_volumes(make_floating_hemisphere(1.0, 8, 32));
  EXPECT_NEAR(v.x(), v.z(), kRoundoff);
  EXPECT_NEAR(v.y(), v.z(), kRoundoff);
}

TEST(Shapes, CylinderVolumeIsPolygonPrism) {
  // Vertices on the circle: the body is the prism on the inscribed n-gon, area n/2 r^2 sin(2 pi/n).
  const double r = 1.5, draft = 2.0;
  const int n = 32;
  const PanelMesh mesh = make_vertical_cylinder(r, draft, n, 5, 3, true);
  EXPECT_EQ(mesh.name, "cylinder");
  EXPECT_EQ(mesh.size(), static_cast<std::size_t>(n * 5 + n * 3));
  const double prism = 0.5 * n * r * r * std::sin(2 * pi / n) * draft;
  const Vec3 v = divergence_volumes(mesh);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], prism, kRoundoff * prism) << "estimate " << k;
  // ... and within the O(1/n^2) polygon deficit, (2 pi / n)^2 / 6 = 0.64% here, of pi r^2 d.
  EXPECT_NEAR(prism / (pi * r * r * draft), 1.0, 0.0065);
  EXPECT_TRUE(check_mesh(mesh).empty());
}

TEST(Shapes, BottomMountedCylinderIsClosedBySeaBed) {
  const double r = 1.0, h = 3.0;
  const PanelMesh mesh = make_vertical_cylinder(r, h, 24, 6, 0, false);
  EXPECT_EQ(mesh.size(), 24u * 6u);
  const Vec3 v = divergence_volumes(mesh);
  EXPECT_NEAR(v.z(), 0.0, kRoundoff) << "vertical side: n_z = 0";
  const double prism = 12.0 * r * r * std::sin(2 * pi / 24) * h;
  EXPECT_NEAR(v.x(), prism, kRoundoff * prism);
  // Standing on the sea bed at z = -h the x and y estimates are used: no warning, no error.
  EXPECT_TRUE(check_mesh(mesh, {.depth = h}).empty());
}

TEST(Shapes, BoxVolumeAndNormals) {
  const PanelMesh mesh = make_box(4.0, 2.0, 1.5, 8, 4, 3);
  EXPECT_EQ(mesh.name, "box");
  EXPECT_EQ(mesh.size(), static_cast<std::size_t>(8 * 4 + 2 * 4 * 3 + 2 * 8 * 3));
  const Vec3 v = divergence_volumes(mesh);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], 12.0, kRoundoff * 12.0) << "estimate " << k;
  for (const Panel& p : mesh.panels) {
    // Outward: from the box centre (0, 0, -draft/2) towards the panel.
    EXPECT_GT(p.normal.dot(p.centroid - Vec3(0, 0, -0.75)), 0.0);
  }
  EXPECT_TRUE(check_mesh(mesh).empty());
}

TEST(Shapes, RejectsBadArguments) {
  EXPECT_THROW((void)make_floating_hemisphere(-1.0, 4, 16), std::invalid_argument);
  EXPECT_THROW((void)make_floating_hemisphere(1.0, 4, 2), std::invalid_argument);
  EXPECT_THROW((void)make_vertical_cylinder(1.0, 0.0, 16, 4, 2, true), std::invalid_argument);
  EXPECT_THROW((void)make_box(1.0, 1.0, 1.0, 0, 1, 1), std::invalid_argument);
}

}  // namespace
}  // namespace tethys
