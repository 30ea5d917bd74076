// Rigid-body kinematics and the body's own matrices: pose (finite translation and rotation), the
// 6×6 mass matrix and gravity restoring about the reference point, and the tangent stiffness of a
// force applied at a body point (the building block of tethers, weight and buoyancy).
// Conventions: docs/motion_theory.md §1–2 (WAMIT User Manual §3.1 for the matrices).
#pragma once

#include "motion/model.hpp"

namespace tethys::motion {

/// [a]× with [a]× b = a × b.
[[nodiscard]] Mat3 skew(const Vec3& a);

/// Position of the body: the reference point moved by `translation`, the body turned by `rotation`
/// about it. A body point p (given at the mean position) is at ref + translation + rotation (p − ref).
struct Pose {
  Vec3 translation{Vec3::Zero()};     ///< [m]
  Mat3 rotation{Mat3::Identity()};    ///< proper orthogonal

  /// Where the body point `mean_point` [m] is in this pose, for reference point `ref` [m].
  [[nodiscard]] Vec3 position(const Vec3& mean_point, const Vec3& ref) const {
    return ref + translation + rotation * (mean_point - ref);
  }
  /// Rotation vector (axis × angle) [rad]; for small angles ≈ (roll, pitch, yaw).
  [[nodiscard]] Vec3 rotation_vector() const;
  /// (translation, rotation vector) [m, rad].
  [[nodiscard]] Vec6 displacement() const;
  /// This pose moved by a small increment dx = (dt, dθ): translation + dt, rotation exp([dθ]×) R, i.e.
  /// dθ is a rotation about global axes through the displaced reference point (the 6-DOF convention
  /// of the linear equations of motion).
  [[nodiscard]] Pose incremented(const Vec6& dx) const;
};

/// The 3×6 map from the six rigid-body displacements ξ (about the reference point) to the
/// displacement of a point at arm r from it: u = ξ_t + ξ_θ × r = [I, −[r]×] ξ.
[[nodiscard]] Eigen::Matrix<double, 3, 6> point_jacobian(const Vec3& arm);

/// 6×6 rigid-body mass matrix about `ref` [kg, kg m, kg m²]:
///   [[m I, −m[r_G]×], [m[r_G]×, I_G − m[r_G]×[r_G]×]],  r_G = CoG − ref (WAMIT User Manual eq. 3.9).
[[nodiscard]] Mat6 rigid_body_mass_matrix(const MassProperties& mass, const Vec3& ref);

/// Gravity (body weight) restoring about `ref`, to add to the buoyancy-only hydrostatic stiffness of
/// the HydroDatabase (WAMIT User Manual §3.1): C44 = C55 = −m g z_G, C46 = m g x_G, C56 = m g y_G,
/// with (x_G, y_G, z_G) = CoG − ref; all other terms zero (C is not symmetric, as WAMIT's).
[[nodiscard]] Mat6 gravity_stiffness(const MassProperties& mass, double g, const Vec3& ref);

/// Tangent stiffness K = −∂Q/∂ξ of the generalised force Q = (f, r × f) of a force f applied at a
/// body point at arm r from the (displaced) reference point, whose change with the point's
/// displacement is df = −spring du (spring = 0 for a dead load such as weight):
///   K = [[S, −S[r]×], [[r]×S, −[f]×[r]× − [r]×S[r]×]]   (docs/motion_theory.md eq. 2.3).
[[nodiscard]] Mat6 point_force_stiffness(const Vec3& force, const Vec3& arm, const Mat3& spring);

/// The change of reference point for 6×6 matrices: with d = P − O, displacements about O are
/// ξ_O = T ξ_P, T = [[I, [d]×], [0, I]], so a mass or added-mass matrix about P is Tᵀ M_O T.
[[nodiscard]] Mat6 shift_matrix(const Vec3& d);

/// Generalised force (f, r × f) of a force f at arm r.
[[nodiscard]] Vec6 generalised_force(const Vec3& force, const Vec3& arm);

}  // namespace tethys::motion
