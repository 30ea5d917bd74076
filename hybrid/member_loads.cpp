#include "hybrid/member_loads.hpp"

#include <algorithm>
#include <iterator>
#include <map>

namespace tethys::hybrid {

namespace {

using cdouble = std::complex<double>;

/// r × f for a real r and a complex f, by the cross matrix (Eigen's cross() conjugates complex
/// results: the moment of a complex force must stay linear in the force).
Vec3c cross(const Vec3& r, const Vec3c& f) { return cross_matrix(r).cast<cdouble>() * f; }

/// Σ joints of one pair of columns (force, moment about the joint) as a load about `reference_point`.
Vec6c joint_sum(const FrequencyLoads& loads, const Vec3& reference_point, Vec3c JointLoad::*force, Vec3c JointLoad::*moment) {
  Vec6c total = Vec6c::Zero();
  for (const JointLoad& j : loads.joints) {
    total.head<3>() += j.*force;
    total.tail<3>() += j.*moment + cross(j.position - reference_point, j.*force);
  }
  return total;
}

/// Joint `id` of `joints`, appended at `position` when it is not there yet.
JointLoad& joint_of(std::vector<JointLoad>& joints, const std::string& id, const Vec3& position) {
  const auto found = std::find_if(joints.begin(), joints.end(), [&](const JointLoad& j) { return j.joint == id; });
  if (found != joints.end()) return *found;
  JointLoad added;
  added.joint = id;
  added.position = position;
  joints.push_back(added);
  return joints.back();
}

/// Where `point` lies along the member's joint-to-joint line, 0 at joint a, 1 at joint b (½ for
/// coincident joints): a force there splits (1 − t, t) between the joints and keeps its line of action.
double joint_fraction(const MemberAxis& axis, const Vec3& point) {
  const Vec3 ja = axis.joint_a_position, jb = axis.joint_b_position;
  const double span = (jb - ja).squaredNorm();
  return span > 0 ? (point - ja).dot(jb - ja) / span : 0.5;
}

}  // namespace

std::vector<Vec6c> group_loads(const MemberFrequencyShares& shares, std::size_t heading, const Vec6c* motions) {
  std::vector<Vec6c> out;
  const double w = shares.omega;
  for (const MemberShare& g : shares.groups) {
    Vec6c load = g.excitation.at(heading);
    // Radiation force of a motion ξ e^{iωt}: −(−ω² A + iω B) ξ.
    if (motions) load += (w * w * g.added_mass.cast<cdouble>() - cdouble(0, w) * g.radiation_damping.cast<cdouble>()) * *motions;
    out.push_back(load);
  }
  return out;
}

FrequencyLoads member_loads(const MemberFrequencyShares& shares, const std::vector<Vec6c>& loads,
                            const std::vector<MemberAxis>& axes, const bem::Environment& environment,
                            const Vec3& reference_point, double heading_deg) {
  FrequencyLoads out;
  out.omega = shares.omega;
  out.heading_deg = heading_deg;
  std::map<int, std::size_t> member_slot;
  const auto joint = [&](const std::string& id, const Vec3& position) -> JointLoad& { return joint_of(out.joints, id, position); };
  // Member load points first (the mid-point of each member's stretch of axis, its segments'
  // stretches joined), so segments can be moved onto them.
  for (const MemberShare& m : per_member(shares).groups) {
    MemberLoad load;
    load.member = m.member;
    load.point = m.has_axis ? Vec3(0.5 * (m.axis_a + m.axis_b)) : reference_point;
    member_slot[m.member] = out.members.size();
    out.members.push_back(load);
  }
  for (std::size_t k = 0; k < shares.groups.size(); ++k) {
    const MemberShare& g = shares.groups[k];
    const Vec6c& load = loads.at(k);
    const Vec3 p = g.has_axis ? Vec3(0.5 * (g.axis_a + g.axis_b)) : reference_point;
    const Vec3c force = load.head<3>();
    const Vec3c correction = load.tail<3>() - cross(p - reference_point, force);  // moment about p
    MemberLoad& m = out.members[member_slot.at(g.member)];
    m.force += force;
    m.moment += correction + cross(p - m.point, force);
    const MemberAxis* axis = find_axis(axes, g.member);
    if (!g.has_axis || !axis) {
      JointLoad& j = joint("reference_point", reference_point);
      j.force += force;
      j.moment += correction + cross(p - reference_point, force);
      continue;
    }
    // Split between the end joints at the point's fraction along the joint-to-joint line: the
    // two parts have no moment about p; the correction is shared equally.
    const double t = joint_fraction(*axis, p);
    JointLoad& a = joint(axis->joint_a, axis->joint_a_position);
    a.force += (1 - t) * force;
    a.moment += 0.5 * correction;
    JointLoad& b = joint(axis->joint_b, axis->joint_b_position);
    b.force += t * force;
    b.moment += 0.5 * correction;
  }
  return out;
}

void add_inertia_loads(FrequencyLoads& loads, const std::vector<MemberAxis>& axes, const Vec6c& motions,
                       const Vec3& reference_point) {
  for (const MemberAxis& axis : axes) {
    if (!(axis.mass_per_length > 0)) continue;
    const InertiaLoad inertia = inertia_load(axis, loads.omega, motions, reference_point);
    auto row = std::find_if(loads.members.begin(), loads.members.end(), [&](const MemberLoad& m) { return m.member == axis.id; });
    if (row == loads.members.end()) {
      MemberLoad dry;
      dry.member = axis.id;
      dry.point = inertia.centre;
      loads.members.push_back(dry);
      row = std::prev(loads.members.end());
    }
    row->inertia_force += inertia.force;
    row->inertia_moment += inertia.moment + cross(inertia.centre - row->point, inertia.force);
    const double t = joint_fraction(axis, inertia.centre);
    JointLoad& a = joint_of(loads.joints, axis.joint_a, axis.joint_a_position);
    a.inertia_force += (1 - t) * inertia.force;
    a.inertia_moment += 0.5 * inertia.moment;
    JointLoad& b = joint_of(loads.joints, axis.joint_b, axis.joint_b_position);
    b.inertia_force += t * inertia.force;
    b.inertia_moment += 0.5 * inertia.moment;
  }
}

Vec6c joint_inertia_total(const FrequencyLoads& loads, const Vec3& reference_point) {
  return joint_sum(loads, reference_point, &JointLoad::inertia_force, &JointLoad::inertia_moment);
}

Vec6c joint_total(const FrequencyLoads& loads, const Vec3& reference_point) {
  return joint_sum(loads, reference_point, &JointLoad::force, &JointLoad::moment);
}

}  // namespace tethys::hybrid
