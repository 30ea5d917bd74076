// Panel -> member assignment for foreign meshes (Embree ray parity and closest-point queries):
// the mesher's own ISSC TLP mesh, with its member ids forgotten, gets them back.
#include "io/model_reader.hpp"
#include "mesher/member_assignment.hpp"
#include "mesher/spaceframe_mesher.hpp"

#include <gtest/gtest.h>

#include <map>

namespace tethys {
namespace {

std::string model_path(const std::string& name) { return std::string(TETHYS_SOURCE_DIR) + "/meshes/" + name + ".yaml"; }

TEST(MesherAssignment, IsscPanelsGetTheirMembersBack) {
  const SpaceFrameModel model = io::read_model(model_path("issc_tlp"));
  const SpaceFrameMesh own = mesh_space_frame(model);
  PanelMesh foreign = own.mesh;
  for (MemberId& id : foreign.member) id = MemberId{-1};
  const SpaceFrameMesh assigned = assign_foreign_mesh(model, foreign);
  ASSERT_EQ(assigned.mesh.size(), own.mesh.size());
  int same = 0, lids_same = 0, lids = 0, unassigned = 0;
  for (std::size_t i = 0; i < own.mesh.size(); ++i) {
    same += assigned.mesh.member[i] == own.mesh.member[i];
    unassigned += assigned.mesh.member[i].value == 0;
    if (own.mesh.kind[i] == PanelKind::lid) {
      ++lids;
      lids_same += assigned.mesh.member[i] == own.mesh.member[i];
    }
  }
  const double agreement = static_cast<double>(same) / own.mesh.size();
  std::printf("ISSC TLP: %d of %zu panels (%.2f%%) get the mesher's member back, %d unassigned, %.3f s\n", same,
              own.mesh.size(), 100 * agreement, unassigned, assigned.quality.seconds);
  EXPECT_EQ(unassigned, 0);
  EXPECT_EQ(lids_same, lids) << "lid centroids lie inside their column";
  // The pontoon walls between the load-free end and the curved column wall lie nearer the column's
  // surface than the pontoon's; the normal test gives them to the pontoon all the same.
  EXPECT_GT(agreement, 0.99);
  EXPECT_EQ(assigned.members.size(), 12u);
}

TEST(MesherAssignment, PointsFarFromEveryMemberAreHull) {
  const SpaceFrameModel model = io::read_model(model_path("cylinder"));
  const SpaceFrameMesh own = mesh_space_frame(model);
  const std::vector<AssignmentQuery> points{{Vec3(0, 0, -0.5)}, {Vec3(1.0, 0, -0.7)}, {Vec3(5, 5, -1)}, {Vec3(0, 0, -1.55)}};
  std::vector<double> reach;
  for (std::size_t k = 0; k < own.solids.size(); ++k) reach.push_back(0.1);
  const std::vector<MemberId> ids = nearest_members(points, own.solids, reach);
  EXPECT_EQ(ids[0].value, 1) << "inside";
  EXPECT_EQ(ids[1].value, 1) << "on the wall";
  EXPECT_EQ(ids[2].value, 0) << "far away";
  EXPECT_EQ(ids[3].value, 1) << "5 cm below the keel, within reach";
}

}  // namespace
}  // namespace tethys
