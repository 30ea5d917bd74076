// Morison-only members (braces, tethers, risers in the model: slender, no panels): their inertia
// as member shares in the same 6-DOF form as the panelled members' — added mass from Ca on the
// true section and the wave force (1 + Ca) ρ A a⊥ from the undisturbed acceleration normal to the
// axis (Morison et al. 1950; DNV-RP-C205 §6.2) — so that the motion solver assembles both alike.
// Their drag stays in the motion solver, which linearises it on the relative velocity.
#pragma once

#include "hybrid/member_axes.hpp"
#include "hybrid/member_shares.hpp"

#include <vector>

namespace tethys::hybrid {

/// One share (segment 0, no damping) per Morison-only member of `axes` with a wetted part, at
/// frequency ω [rad/s] (wavenumber k [1/m]), about `reference_point`, per unit wave amplitude for
/// the headings [deg]:
///   A = ∫ ρ Ca A(s) Jᵀ P⊥ J ds,   X = ∫ ρ (1 + Ca) A(s) Jᵀ P⊥ a_I(x) ds,
/// J = [I, −(x − ref)×] the rigid-body velocity map, P⊥ = I − e1 e1ᵀ, a_I = iω∇φ_I, integrated by
/// Gauss–Legendre (16 points per wetted length, more for long members in short waves).
[[nodiscard]] std::vector<MemberShare> morison_member_shares(const std::vector<MemberAxis>& axes, double omega,
                                                             double wavenumber, const bem::Environment& environment,
                                                             const Vec3& reference_point,
                                                             const std::vector<double>& heading_deg);

}  // namespace tethys::hybrid
