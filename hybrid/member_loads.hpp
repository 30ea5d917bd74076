// Hydrodynamic loads on every member for structural models: the wave excitation and, once RAOs
// exist, the radiation load of the body's motion, per unit wave amplitude, as complex transfer
// functions per member, and as equivalent nodal loads at the space-frame joints (each segment's
// force split between the member's end joints so that it keeps its line of action, its moment
// correction shared equally). The joint loads sum to the body's total hydrodynamic load.
#pragma once

#include "hybrid/member_axes.hpp"
#include "hybrid/member_shares.hpp"
#include "hybrid/morison_form.hpp"

#include <string>
#include <vector>

namespace tethys::hybrid {

/// One member's load at one frequency and heading [N/m, N m/m], global axes.
struct MemberLoad {
  int member{0};
  Vec3 point{Vec3::Zero()};   ///< where `force` acts: mid-point of the member's wetted axis [m]
  Vec3c force{Vec3c::Zero()};
  Vec3c moment{Vec3c::Zero()};  ///< about `point` (the member's moment correction)
};

/// One joint's equivalent load [N/m, N m/m], global axes, the moment about the joint.
struct JointLoad {
  std::string joint;  ///< joint id; "reference_point" for groups without joints (member 0)
  Vec3 position{Vec3::Zero()};
  Vec3c force{Vec3c::Zero()};
  Vec3c moment{Vec3c::Zero()};
};

struct FrequencyLoads {
  double omega{0};
  double heading_deg{0};
  std::vector<MemberLoad> members;
  std::vector<JointLoad> joints;
};

/// The 6-DOF load of each group of `shares` about the reference point for heading index `heading`:
/// L_g = X_g + (ω² A_g − iω B_g) ξ, with ξ the body's motion amplitudes about the reference point
/// (rotations in rad/m); ξ empty: the body held fixed (excitation alone).
[[nodiscard]] std::vector<Vec6c> group_loads(const MemberFrequencyShares& shares, std::size_t heading,
                                             const Vec6c* motions);

/// Member and joint loads from the group loads `loads` (one per group of `shares`, about
/// `reference_point`). Groups whose member has no axis in `axes` act at the reference point.
[[nodiscard]] FrequencyLoads member_loads(const MemberFrequencyShares& shares, const std::vector<Vec6c>& loads,
                                          const std::vector<MemberAxis>& axes, const bem::Environment& environment,
                                          const Vec3& reference_point, double heading_deg);

/// Σ joints: the total force and moment about `reference_point` (the check against the body load).
[[nodiscard]] Vec6c joint_total(const FrequencyLoads& loads, const Vec3& reference_point);

}  // namespace tethys::hybrid
