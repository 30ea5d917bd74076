#include "hybrid/model_axes.hpp"

namespace tethys::hybrid {

std::vector<MemberAxis> member_axes(const SpaceFrameMesh& meshed) {
  const SpaceFrameModel& model = meshed.expanded;
  std::vector<MemberAxis> axes;
  for (const MemberTableRow& row : meshed.members) {
    const Member* member = model.find_member(row.member_id);
    if (!member) continue;
    MemberAxis axis;
    axis.id = row.member_id;
    axis.name = row.name;
    axis.end_a = row.end_a;
    axis.end_b = row.end_b;
    axis.joint_a = member->joint_a;
    axis.joint_b = member->joint_b;
    axis.joint_a_position = joint_position(model, member->joint_a);
    axis.joint_b_position = joint_position(model, member->joint_b);
    const std::array<Vec3, 3> frame = member_frame(axis.joint_a_position, axis.joint_b_position,
                                                   member->section.orientation_deg);
    for (int k = 0; k < 3; ++k) axis.frame.col(k) = frame[static_cast<std::size_t>(k)];
    axis.section_area_a = row.section_area_a;
    axis.section_area_b = row.section_area_b;
    axis.morison_only = member->kind == MemberKind::morison;
    axis.ca = member->morison ? member->morison->ca : 1.0;
    axis.segments = member->segments.value_or(1);
    axis.growth = resolve_panelling(model, *member).growth;
    axis.mass_per_length = member->mass_per_length.value_or(0.0);
    axes.push_back(axis);
  }
  return axes;
}

std::map<int, double> excitation_load_factors(const SpaceFrameModel& expanded) {
  std::map<int, double> factors;
  for (const Member& member : expanded.members) {
    const auto found = expanded.load_factors.find(member.category);
    factors[member.id] = found == expanded.load_factors.end() ? 1.0 : found->second;
  }
  return factors;
}

}  // namespace tethys::hybrid
