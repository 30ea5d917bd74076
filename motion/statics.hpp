// Static offset (SEAFLOATER's "non-linear static offset analysis", seed 000): Newton–Raphson on
// all six degrees of freedom for the pose where tethers, weight, buoyancy and the mean
// environmental loads (current drag on Morison elements, mean wave drift, mean wind, point loads)
// balance. Tethers use the exact geometry; the weight is exact at the rotated CoG; the buoyancy is
// linearised about the mean position through the hydrostatic stiffness (its waterplane terms give
// the change of buoyancy with set-down exactly for wall-sided hulls). docs/motion_theory.md §7.
#pragma once

#include "bem/hydrostatics.hpp"
#include "motion/morison.hpp"
#include "motion/tethers.hpp"

#include <vector>

namespace tethys::motion {

/// A dead load (fixed direction) applied at a body point, e.g. a wind force at its centre of pressure.
struct PointLoad {
  Vec3 force{Vec3::Zero()};  ///< [N], global axes
  Vec3 point{Vec3::Zero()};  ///< body point at the mean position [m]
};

/// Mean environmental loads. Vec6 loads are (force, moment about the reference point) and move
/// with the body (their moment is about the displaced reference point).
struct StaticLoads {
  Vec6 mean_drift{Vec6::Zero()};   ///< mean wave drift [N, N m]
  Vec6 wind{Vec6::Zero()};         ///< mean wind [N, N m]
  std::vector<PointLoad> point_loads;
  CurrentProfile current;          ///< current drag on MotionModel::morison, at the displaced pose
  double load_factor{1.0};         ///< ULS factor on all the loads above (seed 000: E = 1.3 typically)
};

struct StaticOptions {
  int max_iterations{60};
  double tolerance{1e-10};  ///< on the residual force relative to the largest of m g, ρ g V, Σ T
};

struct StaticResult {
  Pose pose;
  Vec6 offset{Vec6::Zero()};          ///< (translation of the reference point, rotation vector) [m, rad]
  double set_down{0};                 ///< −(vertical translation of the reference point) [m], > 0 down
  std::vector<TetherState> tethers;   ///< at the offset
  Mat6 tether_stiffness{Mat6::Zero()};   ///< tethers alone at the offset [SI]
  Mat6 tangent_stiffness{Mat6::Zero()};  ///< hydrostatic + gravity + tethers + extra: the dynamics' C
  Vec6 environmental_load{Vec6::Zero()}; ///< factored current + drift + wind + point loads at the offset
  Vec6 current_load{Vec6::Zero()};       ///< factored current drag alone
  Vec6 residual{Vec6::Zero()};           ///< out-of-balance load at the end [N, N m]
  int iterations{0};
  bool converged{false};
};

/// Sum of all generalised forces on the body at `pose` (tethers, weight, linearised buoyancy,
/// extra stiffness, factored environmental loads) [N, N m] about the displaced reference point;
/// zero at equilibrium. `hydrostatics` must be about model.reference_point.
[[nodiscard]] Vec6 static_residual(const MotionModel& model, const bem::Hydrostatics& hydrostatics,
                                   const bem::Environment& environment, const StaticLoads& loads, const Pose& pose);

/// Newton–Raphson from the mean position. Never throws for non-convergence: check `converged`.
/// Throws InputError for bad tethers or Morison elements (named).
[[nodiscard]] StaticResult solve_static_offset(const MotionModel& model, const bem::Hydrostatics& hydrostatics,
                                               const bem::Environment& environment, const StaticLoads& loads = {},
                                               const StaticOptions& options = {});

/// The tangent stiffness at a pose (what StaticResult::tangent_stiffness holds): the hydrostatic
/// stiffness + the exact point-force tangent of the weight at the rotated CoG + tethers + extra.
[[nodiscard]] Mat6 tangent_stiffness(const MotionModel& model, const bem::Hydrostatics& hydrostatics,
                                     const bem::Environment& environment, const Pose& pose);

}  // namespace tethys::motion
