// The hybrid step's view of a meshed space-frame model: one MemberAxis per member of the expanded
// model (mirror images included), from the member table's load-free ends and section areas.
#pragma once

#include "hybrid/member_axes.hpp"
#include "mesher/spaceframe_mesher.hpp"

#include <map>
#include <vector>

namespace tethys::hybrid {

/// Axes of every member of `meshed.expanded`, in member-table order. Segments and their grading
/// come from the member's `segments` and its panelling growth ratio; Morison-only members carry
/// their Ca (1 if the model gives none).
[[nodiscard]] std::vector<MemberAxis> member_axes(const SpaceFrameMesh& meshed);

/// Excitation load factor of each member id (its category's factor, else 1).
[[nodiscard]] std::map<int, double> excitation_load_factors(const SpaceFrameModel& expanded);

}  // namespace tethys::hybrid
