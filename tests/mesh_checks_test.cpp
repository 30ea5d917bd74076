// Mesh pre-flight checks: each defect gives an InputError naming the panel; open meshes warn.
#include "mesher/mesh_checks.hpp"

#include "mesher/errors.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace tethys {
namespace {

using ::testing::HasSubstr;

// The message of the InputError that check_mesh throws ("" if none).
std::string check_error(const PanelMesh& mesh, const MeshCheckOptions& options = {}) {
  try {
    (void)check_mesh(mesh, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

PanelMesh small_box() { return make_box(2.0, 1.0, 1.0, 2, 2, 2); }

TEST(MeshChecks, CleanMeshesPass) {
  EXPECT_TRUE(check_mesh(small_box()).empty());
  EXPECT_TRUE(check_mesh(make_floating_hemisphere(1, 8, 32), {.depth = 1.5}).empty());
}

TEST(MeshChecks, EmptyMesh) {
  PanelMesh mesh;
  mesh.name = "nothing";
  EXPECT_THAT(check_error(mesh), HasSubstr("no panels"));
}

TEST(MeshChecks, NaNCoordinate) {
  PanelMesh mesh = small_box();
  mesh.panels[4].vertices[2].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(check_error(mesh), HasSubstr("panel 5 "));
}

TEST(MeshChecks, ZeroAreaPanel) {
  PanelMesh mesh = small_box();
  // Collinear vertices: make_panel accepts them (distinct points) but the area is zero.
  mesh.panels[2] = make_panel({{0, 0, -1}, {0.5, 0, -1}, {1, 0, -1}});
  const std::string message = check_error(mesh);
  EXPECT_THAT(message, HasSubstr("panel 3 "));
  EXPECT_THAT(message, HasSubstr("zero area"));
}

TEST(MeshChecks, PanelAboveWaterline) {
  PanelMesh mesh = small_box();
  mesh.add(make_panel({{0, 0, -0.5}, {1, 0, -0.5}, {1, 0, 0.25}}));
  const std::string message = check_error(mesh);
  EXPECT_THAT(message, HasSubstr("panel " + std::to_string(mesh.size()) + " "));
  EXPECT_THAT(message, HasSubstr("0.25"));
  // Within the tolerance it passes (vertices written with a few digits sit just above 0).
  PanelMesh nearly = small_box();
  nearly.add(make_panel({{0, 0, -0.5}, {1, 0, -0.5}, {1, 0, 1e-8}}));
  EXPECT_EQ(check_error(nearly), "");
}

TEST(MeshChecks, ReversedNormals) {
  PanelMesh mesh = small_box();
  for (Panel& p : mesh.panels) {
    std::vector<Vec3> v(p.vertices.rbegin() + (4 - p.vertex_count), p.vertices.rend());
    p = make_panel(v);
  }
  EXPECT_THAT(check_error(mesh), HasSubstr("vertex order seems reversed"));
}

TEST(MeshChecks, SeaBedAboveLowestPanel) {
  EXPECT_THAT(check_error(small_box(), {.depth = 0.5}), HasSubstr("sea bed"));
  EXPECT_EQ(check_error(small_box(), {.depth = 1.0}), "");  // standing on the sea bed is allowed
}

TEST(MeshChecks, OpenMeshWarns) {
  PanelMesh mesh = small_box();
  mesh.panels.pop_back();
  mesh.member.pop_back();
  mesh.kind.pop_back();
  const std::vector<std::string> warnings = check_mesh(mesh);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("open"));
}

TEST(MeshChecks, LidPanelsAreNotPartOfTheVolume) {
  PanelMesh mesh = small_box();
  // A real lid at z = 0 adds nothing to any estimate anyway; this one sits at z = -0.5 so that it
  // would change the z estimate by 1 m^3 (and open the mesh) if it were not skipped.
  mesh.add(make_panel({{-1, -0.5, -0.5}, {-1, 0.5, -0.5}, {1, 0.5, -0.5}, {1, -0.5, -0.5}}), MemberId{},
           PanelKind::lid);
  EXPECT_TRUE(check_mesh(mesh).empty());
  EXPECT_NEAR(divergence_volumes(mesh).z(), 2.0, 1e-12);
}

}  // namespace
}  // namespace tethys
