// Tether tensions and exact tangent stiffness (see tethers.hpp, docs/motion_theory.md §3).
#include "motion/tethers.hpp"

#include "mesher/errors.hpp"

#include <cmath>
#include <numbers>

namespace tethys::motion {

double unstretched_length(const Tether& tether) {
  const std::string who = "tether '" + tether.name + "'";
  if (!(tether.axial_stiffness > 0)) throw InputError(who + ": axial stiffness EA must be positive");
  const double mean_length = (tether.top - tether.bottom).norm();
  if (!(mean_length > 0)) throw InputError(who + ": top and bottom coincide");
  if (tether.unstretched_length > 0) return tether.unstretched_length;
  if (!(tether.pretension >= 0)) throw InputError(who + ": negative pretension");
  // T = EA (l − L0)/L0 at the mean length.
  return mean_length / (1 + tether.pretension / tether.axial_stiffness);
}

TetherState tether_state(const Tether& tether, const Pose& pose, const Vec3& ref) {
  TetherState s;
  s.unstretched_length = unstretched_length(tether);
  s.top = pose.position(tether.top, ref);
  const Vec3 d = s.top - tether.bottom;
  s.length = d.norm();
  if (!(s.length > 0)) throw InputError("tether '" + tether.name + "': top reaches the anchor");
  s.direction = d / s.length;
  const double strain = (s.length - s.unstretched_length) / s.unstretched_length;
  s.slack = strain <= 0;
  s.tension = s.slack ? 0.0 : tether.axial_stiffness * strain;
  s.axial_stiffness = s.slack ? 0.0 : tether.axial_stiffness / s.unstretched_length;
  return s;
}

std::vector<TetherState> tether_states(const std::vector<Tether>& tethers, const Pose& pose, const Vec3& ref) {
  std::vector<TetherState> states;
  states.reserve(tethers.size());
  for (const Tether& t : tethers) states.push_back(tether_state(t, pose, ref));
  return states;
}

Vec6 tether_force(const std::vector<Tether>& tethers, const Pose& pose, const Vec3& ref) {
  Vec6 q = Vec6::Zero();
  const Vec3 origin = ref + pose.translation;
  for (const Tether& t : tethers) {
    const TetherState s = tether_state(t, pose, ref);
    q += generalised_force(-s.tension * s.direction, s.top - origin);
  }
  return q;
}

Mat6 tether_stiffness(const std::vector<Tether>& tethers, const Pose& pose, const Vec3& ref) {
  Mat6 k = Mat6::Zero();
  const Vec3 origin = ref + pose.translation;
  for (const Tether& t : tethers) {
    const TetherState s = tether_state(t, pose, ref);
    // f = −T(l) e, l = |p − b|, e = (p − b)/l: ∂f/∂p = −[(dT/dl) e eᵀ + (T/l)(I − e eᵀ)].
    const Mat3 ee = s.direction * s.direction.transpose();
    const Mat3 spring = s.axial_stiffness * ee + (s.tension / s.length) * (Mat3::Identity() - ee);
    k += point_force_stiffness(-s.tension * s.direction, s.top - origin, spring);
  }
  return k;
}

Mat6 tether_stiffness_finite_difference(const std::vector<Tether>& tethers, const Pose& pose, const Vec3& ref,
                                        double step) {
  Mat6 k;
  for (int j = 0; j < 6; ++j) {
    Vec6 dx = Vec6::Zero();
    dx(j) = step;
    const Vec6 plus = tether_force(tethers, pose.incremented(dx), ref);
    const Vec6 minus = tether_force(tethers, pose.incremented(-dx), ref);
    k.col(j) = -(plus - minus) / (2 * step);
  }
  return k;
}

Eigen::Matrix<double, 1, 6> tension_sensitivity(const TetherState& state, const Pose& pose, const Vec3& ref) {
  // δl = e · δp, δp = J(r) ξ; δT = (EA/L0) δl.
  return state.axial_stiffness * state.direction.transpose() * point_jacobian(state.top - ref - pose.translation);
}

Mat6 lumped_tether_mass(const std::vector<Tether>& tethers, const std::vector<TetherState>& states,
                        const Pose& pose, const Vec3& ref, double rho) {
  Mat6 m = Mat6::Zero();
  const Vec3 origin = ref + pose.translation;
  for (std::size_t i = 0; i < tethers.size(); ++i) {
    const Tether& t = tethers[i];
    const TetherState& s = states[i];
    const double axial = t.mass_per_length * s.length / 3;
    const double added = t.added_mass_coefficient * rho * std::numbers::pi * t.diameter * t.diameter / 4;
    const double lateral = (t.mass_per_length + added) * s.length / 3;
    const Mat3 ee = s.direction * s.direction.transpose();
    const Mat3 point_mass = axial * ee + lateral * (Mat3::Identity() - ee);
    const auto j = point_jacobian(s.top - origin);
    m += j.transpose() * point_mass * j;
  }
  return m;
}

}  // namespace tethys::motion
