// Panelling of single members: area-preserving sections, grading toward the free surface, caps,
// and lone members meshed whole (cylinder, box, cone) against their closed-form volumes.
#include "io/model_reader.hpp"
#include "mesher/member_panelling.hpp"
#include "mesher/mesh_checks.hpp"
#include "mesher/spaceframe_mesher.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tethys {
namespace {

using std::numbers::pi;

// The polygons are built to keep the area exactly; what is left is round-off.
constexpr double kAreaTolerance = 1e-9;

Section circle(double d) {
  Section s;
  s.shape = SectionShape::circular;
  s.diameter = d;
  return s;
}

Section box(double w, double h, double b) {
  Section s;
  s.shape = SectionShape::box;
  s.width = w;
  s.height = h;
  s.bilge_radius = b;
  return s;
}

TEST(MesherSection, CirclePolygonKeepsTheArea) {
  for (const int n : {4, 8, 12, 32, 64, 100}) {
    const std::vector<Vec2> p = section_polygon(circle(16.87), 0, n, 3.0);
    EXPECT_EQ(p.size() % 4, 0u) << "n rounded to a multiple of 4";
    EXPECT_NEAR(polygon_area(p) / (pi * 8.435 * 8.435), 1.0, kAreaTolerance) << "n = " << n;
  }
}

TEST(MesherSection, BoxWithBilgeRadiusKeepsTheArea) {
  for (const double b : {0.0, 0.5, 1.5, 3.75}) {
    for (const double target : {0.4, 1.0, 3.0, 20.0}) {
      const Section s = box(7.5, 10.5, b);
      const std::vector<Vec2> p = section_polygon(s, 0, 32, target);
      EXPECT_NEAR(polygon_area(p) / s.area(), 1.0, kAreaTolerance) << "bilge " << b << ", target " << target;
    }
  }
}

TEST(MesherSection, ConeKeepsTheAreaAlongItsLength) {
  Section s;
  s.shape = SectionShape::cone;
  s.diameter = 10;
  s.diameter_b = 6;
  for (const double f : {0.0, 0.3, 1.0}) {
    EXPECT_NEAR(polygon_area(section_polygon(s, f, 24, 1.0)) / s.area(f), 1.0, kAreaTolerance);
  }
}

TEST(MesherStations, GradedTowardTheFreeSurface) {
  // A column from z = -35 to +10: a station at z = 0, panel lengths growing by at most the
  // growth ratio (plus the rounding of whole counts) away from it, never above the target.
  ResolvedPanelling controls;
  controls.target_length = 4;
  controls.surface_length = 0.5;
  controls.growth = 1.3;
  MemberExtent extent;
  extent.t_start = 0;
  extent.t_end = 45;
  const std::vector<double> t = axial_stations(Vec3(0, 0, -35), Vec3::UnitZ(), extent, controls);
  bool has_waterline = false;
  for (const double s : t) has_waterline = has_waterline || std::abs(s - 35) < 1e-12;
  EXPECT_TRUE(has_waterline);
  double previous = 0;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double h = t[k + 1] - t[k];
    EXPECT_LE(h, controls.target_length * (1 + 1e-9));
    const double z_mid = -35 + 0.5 * (t[k] + t[k + 1]);
    if (std::abs(z_mid) < 0.5) {
      EXPECT_LE(h, 1.5 * controls.surface_length) << "panel at the waterline";
    }
    if (k > 0) {
      EXPECT_LE(std::max(h, previous) / std::min(h, previous), 1.6) << "station " << k;
    }
    previous = h;
  }
}

/// A one-member model from YAML text.
SpaceFrameModel one_member(const std::string& section, const std::string& panelling, double z_keel, double z_top,
                           const std::string& ends = "[closed, open]") {
  return io::parse_model("joints:\n  - {id: a, x: 0, y: 0, z: " + std::to_string(z_keel) +
                             "}\n  - {id: b, x: 0, y: 0, z: " + std::to_string(z_top) +
                             "}\nmembers:\n  - {id: 1, joints: [a, b], ends: " + ends + ", section: " + section +
                             ", panelling: " + panelling + "}\n",
                         "one.yaml");
}

TEST(MesherLoneMember, CylinderKeepsItsVolumeAndWaterplane) {
  const SpaceFrameMesh m = mesh_space_frame(
      one_member("{shape: circular, diameter: 2}", "{circumferential: 40, target_length: 0.2, surface_length: 0.1}", -1.5, 0.5));
  const double volume = pi * 1.5;
  EXPECT_NEAR(m.quality.volume_estimates.z() / volume, 1.0, kAreaTolerance);
  EXPECT_NEAR(m.quality.volume_estimates.x() / volume, 1.0, kAreaTolerance);
  EXPECT_NEAR(m.quality.waterplane_area / pi, 1.0, kAreaTolerance);
  EXPECT_EQ(m.quality.open_edges, 0);
  EXPECT_EQ(m.quality.triangles, 40) << "hull: quads but for the fan at the centre of the bottom cap";
  EXPECT_TRUE(check_mesh(m.mesh).empty());
  ASSERT_EQ(m.members.size(), 1u);
  EXPECT_NEAR(m.members[0].displaced_volume / volume, 1.0, kAreaTolerance);
  EXPECT_EQ(m.members[0].hull_panels + m.members[0].lid_panels, static_cast<int>(m.mesh.size()));
}

TEST(MesherLoneMember, BoxWithBilgeKeepsItsVolume) {
  const SpaceFrameMesh m = mesh_space_frame(
      one_member("{shape: box, width: 6, height: 4, bilge_radius: 1, orientation_deg: 30}", "{target_length: 0.5}", -10, 3));
  const double area = 24 - (4 - pi);
  EXPECT_NEAR(m.quality.volume_estimates.z() / (area * 10), 1.0, kAreaTolerance);
  EXPECT_NEAR(m.quality.waterplane_area / area, 1.0, kAreaTolerance);
  EXPECT_EQ(m.quality.open_edges, 0);
}

TEST(MesherLoneMember, ConeKeepsTheFrustumVolume) {
  // Frustum from d = 6 m at z = -5 to d = 4 m at z = +1, cut at z = 0 where d = 6 - 2 (5/6):
  // V = L/3 (A0 + A1 + sqrt(A0 A1)), which similar polygons of the true areas keep exactly.
  const SpaceFrameMesh m = mesh_space_frame(one_member("{shape: cone, diameters: [6, 4]}", "{target_length: 0.5}", -5, 1));
  const double d1 = 6 - 2 * 5.0 / 6.0;
  const double a0 = pi * 9, a1 = pi * d1 * d1 / 4;
  const double volume = 5.0 / 3.0 * (a0 + a1 + std::sqrt(a0 * a1));
  EXPECT_NEAR(m.quality.volume_estimates.z() / volume, 1.0, kAreaTolerance);
  EXPECT_NEAR(m.quality.waterplane_area / a1, 1.0, kAreaTolerance);
  EXPECT_EQ(m.quality.open_edges, 0);
}

}  // namespace
}  // namespace tethys
