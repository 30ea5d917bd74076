// The rigid-body inertia part of the member loads: the d'Alembert load −∫ μ a ds of each member's
// structural mass (the model's `mass_per_length`, uniform between the load-free ends) under the
// body's first-order motion. With the motion ξ e^{iωt} about the reference point r₀, a point x of
// the body accelerates by a = −ω² (ξ_t + ξ_r × (x − r₀)), so the load is ω² M_m ξ with M_m the
// member's 6×6 rigid-body mass matrix about r₀ (Newman 1977, Marine Hydrodynamics §6.15, for the
// mass matrix of a rigid body; a uniform rod's inertia about its centre is μL³/12 (I − e eᵀ)).
// Global (inertial) axes, as the hydrodynamic member loads: the weight is constant there, so it
// adds no first-order load at the moving joints.
#pragma once

#include "hybrid/member_axes.hpp"
#include "hybrid/member_shares.hpp"
#include "hybrid/morison_form.hpp"

namespace tethys::hybrid {

/// Member `axis`'s rigid-body mass matrix about `reference_point` [kg, kg m, kg m²]: a uniform
/// line mass `axis.mass_per_length` from end_a to end_b (zero for a member without mass).
[[nodiscard]] Mat6 line_mass_matrix(const MemberAxis& axis, const Vec3& reference_point);

/// The member's inertia load at frequency `omega` [rad/s] for the motion `motions` (about
/// `reference_point`, rotations in rad per m of wave amplitude): the force, which acts at the
/// member's centre of mass (the mid-point of end_a–end_b), and the moment about that point,
/// ω² μL³/12 (ξ_r − e (e·ξ_r)), which is normal to the axis.
struct InertiaLoad {
  Vec3 centre{Vec3::Zero()};
  Vec3c force{Vec3c::Zero()};
  Vec3c moment{Vec3c::Zero()};
};
[[nodiscard]] InertiaLoad inertia_load(const MemberAxis& axis, double omega, const Vec6c& motions,
                                       const Vec3& reference_point);

/// Σ members' mass (of `axes`) [kg]: what the member loads' inertia accounts for, to compare with
/// the model's total mass.
[[nodiscard]] double member_mass(const std::vector<MemberAxis>& axes);

}  // namespace tethys::hybrid
