// Hydrodynamic loads on every member for structural models: the wave excitation and, once RAOs
// exist, the radiation load of the body's motion, per unit wave amplitude, as complex transfer
// functions per member, and as equivalent nodal loads at the space-frame joints (each segment's
// force split between the member's end joints so that it keeps its line of action, its moment
// correction shared equally). The joint loads sum to the body's total hydrodynamic load. With the
// motion known, the members' rigid-body inertia loads (hybrid/inertia_loads) ride beside them.
#pragma once

#include "hybrid/inertia_loads.hpp"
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
  /// The rigid-body inertia load of the member's structural mass (`add_inertia_loads`), the moment
  /// about `point` too; zero without motion or mass.
  Vec3c inertia_force{Vec3c::Zero()};
  Vec3c inertia_moment{Vec3c::Zero()};
};

/// One joint's equivalent load [N/m, N m/m], global axes, the moment about the joint.
struct JointLoad {
  std::string joint;  ///< joint id; "reference_point" for groups without joints (member 0)
  Vec3 position{Vec3::Zero()};
  Vec3c force{Vec3c::Zero()};
  Vec3c moment{Vec3c::Zero()};
  Vec3c inertia_force{Vec3c::Zero()};   ///< as MemberLoad's, lumped the same way
  Vec3c inertia_moment{Vec3c::Zero()};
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

/// Adds to `loads` the rigid-body inertia load of every member of `axes` with a mass, for the body
/// motion `motions` about `reference_point` at `loads.omega`: at the member's load point (a member
/// with mass but no hydrodynamic load, e.g. one out of the water, gets a row of its own at its
/// centre of mass) and at its end joints, the force split by where the centre of mass lies along
/// the joint-to-joint line and the moment about it shared equally (statically equivalent).
void add_inertia_loads(FrequencyLoads& loads, const std::vector<MemberAxis>& axes, const Vec6c& motions,
                       const Vec3& reference_point);

/// Σ joints: the total force and moment about `reference_point` (the check against the body load).
[[nodiscard]] Vec6c joint_total(const FrequencyLoads& loads, const Vec3& reference_point);

/// Σ joints of the inertia loads about `reference_point` (= ω² Σ M_m ξ).
[[nodiscard]] Vec6c joint_inertia_total(const FrequencyLoads& loads, const Vec3& reference_point);

}  // namespace tethys::hybrid
