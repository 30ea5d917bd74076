// Static offset by Newton–Raphson (see statics.hpp, docs/motion_theory.md §7).
#include "motion/statics.hpp"

#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace tethys::motion {
namespace {

/// Buoyancy at the mean position (ρ g V at the centre of buoyancy) linearised with the hydrostatic
/// stiffness: Q_b = Q_b0 − C_hyd x, x = (translation, rotation vector).
Vec6 buoyancy(const MotionModel& model, const bem::Hydrostatics& h, const bem::Environment& env, const Pose& pose) {
  const Vec3 lift(0, 0, env.rho * env.g * h.volume);
  return generalised_force(lift, h.centre_of_buoyancy - model.reference_point) - h.stiffness * pose.displacement();
}

}  // namespace

Vec6 static_residual(const MotionModel& model, const bem::Hydrostatics& hydrostatics, const bem::Environment& env,
                     const StaticLoads& loads, const Pose& pose) {
  const Vec3& ref = model.reference_point;
  const Vec3 origin = ref + pose.translation;
  Vec6 q = tether_force(model.tethers, pose, ref);
  q += generalised_force(Vec3(0, 0, -model.mass.mass * env.g), pose.position(model.mass.centre_of_gravity, ref) - origin);
  q += buoyancy(model, hydrostatics, env, pose);
  q -= model.extra_stiffness * pose.displacement();
  Vec6 environment = loads.mean_drift + loads.wind;
  for (const PointLoad& p : loads.point_loads) environment += generalised_force(p.force, pose.position(p.point, ref) - origin);
  if (!loads.current.points.empty() && !model.morison.empty()) {
    environment += current_drag_force(morison_strips(model.morison, pose, ref, env.rho), loads.current, origin);
  }
  return q + loads.load_factor * environment;
}

Mat6 tangent_stiffness(const MotionModel& model, const bem::Hydrostatics& hydrostatics, const bem::Environment& env,
                       const Pose& pose) {
  const Vec3& ref = model.reference_point;
  const Vec3 arm = pose.position(model.mass.centre_of_gravity, ref) - ref - pose.translation;
  Mat6 k = hydrostatics.stiffness + model.extra_stiffness + tether_stiffness(model.tethers, pose, ref);
  k += point_force_stiffness(Vec3(0, 0, -model.mass.mass * env.g), arm, Mat3::Zero());
  return k;
}

StaticResult solve_static_offset(const MotionModel& model, const bem::Hydrostatics& hydrostatics,
                                 const bem::Environment& env, const StaticLoads& loads, const StaticOptions& options) {
  const Vec3& ref = model.reference_point;
  // Scales for the convergence test: a force and a length.
  double force_scale = std::max(model.mass.mass * env.g, env.rho * env.g * hydrostatics.volume);
  double length_scale = 1;
  for (const Tether& t : model.tethers) {
    force_scale = std::max(force_scale, t.pretension);
    length_scale = std::max(length_scale, (t.top - ref).norm());
  }
  force_scale = std::max(force_scale, 1.0);
  auto size = [&](const Vec6& r) {
    return std::max(r.head<3>().norm(), r.tail<3>().norm() / length_scale) / force_scale;
  };

  StaticResult result;
  Pose pose;
  Vec6 r = static_residual(model, hydrostatics, env, loads, pose);
  int it = 0;
  for (; it < options.max_iterations && size(r) > options.tolerance; ++it) {
    const Mat6 k = tangent_stiffness(model, hydrostatics, env, pose);
    // Q(x + dx) ≈ Q(x) − K dx = 0; a minimum-norm step where K is singular (free yaw, ...).
    const Eigen::CompleteOrthogonalDecomposition<Mat6> solver(k);
    const Vec6 dx = solver.solve(r);
    // Damped Newton with Deuflhard's natural monotonicity test: the step is halved while the
    // simplified correction K⁻¹ Q(trial) (old K) is longer than the Newton step itself. Measuring
    // the residual through K⁻¹ keeps the test fair when stiffnesses differ by orders of magnitude
    // (tether heave EA/L against surge T/l), where |Q| would reject good steps.
    auto length = [&](const Vec6& d) { return std::max(d.head<3>().norm(), d.tail<3>().norm() * length_scale); };
    double step = 1;
    Pose trial = pose.incremented(dx);
    Vec6 r_trial = static_residual(model, hydrostatics, env, loads, trial);
    for (int h = 0; h < 20 && length(solver.solve(r_trial)) > length(dx) * step; ++h) {
      step *= 0.5;
      trial = pose.incremented(step * dx);
      r_trial = static_residual(model, hydrostatics, env, loads, trial);
    }
    pose = trial;
    r = r_trial;
  }
  result.pose = pose;
  result.offset = pose.displacement();
  result.set_down = -pose.translation.z();
  result.tethers = tether_states(model.tethers, pose, ref);
  result.tether_stiffness = tether_stiffness(model.tethers, pose, ref);
  result.tangent_stiffness = tangent_stiffness(model, hydrostatics, env, pose);
  result.residual = r;
  result.iterations = it;
  result.converged = size(r) <= options.tolerance;
  // The environmental part alone, for the report.
  const Vec3 origin = ref + pose.translation;
  Vec6 e = loads.mean_drift + loads.wind;
  for (const PointLoad& p : loads.point_loads) e += generalised_force(p.force, pose.position(p.point, ref) - origin);
  if (!loads.current.points.empty() && !model.morison.empty()) {
    result.current_load =
        loads.load_factor * current_drag_force(morison_strips(model.morison, pose, ref, env.rho), loads.current, origin);
  }
  result.environmental_load = loads.load_factor * e + result.current_load;
  return result;
}

}  // namespace tethys::motion
