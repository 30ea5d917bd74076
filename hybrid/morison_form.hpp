// The member shares re-expressed the way a Morison (strip) model states them — per unit length, in
// the member's own axes, against the member's displaced mass and the undisturbed wave acceleration
// at its axis — and the moment corrections: the part of each share's moment that its force, placed
// on the member axis, does not carry (pressures acting eccentrically to the axis). docs/theory.md,
// "The hybrid".
#pragma once

#include "bem/results.hpp"
#include "hybrid/member_axes.hpp"
#include "hybrid/member_shares.hpp"

#include <vector>

namespace tethys::hybrid {

using Vec3c = Eigen::Vector3cd;

/// One segment of one member in Morison form at one frequency. Local axes: index 0 = e1 (axial),
/// 1 = e2, 2 = e3 (MemberAxis::frame). SI.
struct MorisonForm {
  int member{0}, segment{0};
  Vec3 a{Vec3::Zero()}, b{Vec3::Zero()};  ///< the segment's wetted axis [m]
  double length{0};                       ///< [m]
  double displaced_volume{0};             ///< ∫ A(s) ds over the segment [m^3]
  Vec3 point{Vec3::Zero()};               ///< where its force is placed: the axis mid-point [m]
  /// Added mass per unit length in local axes [kg/m]: the force along e_k per unit translational
  /// acceleration along e_l of the body, divided by the length (translational 3×3 block of A_g).
  Mat3 added_mass_per_length{Mat3::Zero()};
  Mat3 damping_per_length{Mat3::Zero()};  ///< likewise from B_g [kg/(m s)]
  /// Ca_k = added_mass_per_length(k, k) / (ρ A): the added-mass coefficients along e1, e2, e3 [-]
  /// (A = displaced_volume / length).
  Vec3 ca{Vec3::Zero()};
  /// Per heading: the wave force in local axes per unit length [N/m per m], and the complex inertia
  /// coefficient Cm_k = F_k / (ρ V ā_k), ā the undisturbed acceleration iω∇φ_I averaged over the
  /// axis; NaN where |ā_k| < 1e-6 |ā| (no acceleration along that axis to relate the force to).
  std::vector<Vec3c> force_per_length;
  std::vector<Vec3c> cm;
};

/// Morison forms of every group of `shares` with a stretch of axis (MemberShare::has_axis) whose
/// member is in `axes` (other groups are skipped). The heading list is that of the shares' excitation.
[[nodiscard]] std::vector<MorisonForm> morison_forms(const MemberFrequencyShares& shares,
                                                     const std::vector<MemberAxis>& axes,
                                                     const bem::Environment& environment,
                                                     const std::vector<double>& heading_deg);

/// The moment corrections of one group about the body reference point: with the group's force
/// placed at `point`, the moment rows (3..5) of A_g, B_g and X_g minus (point − ref) × force rows.
/// Adding (point − ref) × F + ΔM back gives A_g, B_g, X_g exactly.
struct MomentCorrection {
  int member{0}, segment{0};
  Vec3 point{Vec3::Zero()};  ///< [m]
  Eigen::Matrix<double, 3, 6> added_mass{Eigen::Matrix<double, 3, 6>::Zero()};  ///< [kg m, kg m^2]
  Eigen::Matrix<double, 3, 6> radiation_damping{Eigen::Matrix<double, 3, 6>::Zero()};
  std::vector<Vec3c> excitation;  ///< per heading [N m/m]
};

/// The point a group's force is placed at: the mid-point of its stretch of axis (MemberShare::axis_a,
/// axis_b), or, for a group without one, the reference point itself (then the correction is the
/// whole moment).
[[nodiscard]] std::vector<MomentCorrection> moment_corrections(const MemberFrequencyShares& shares,
                                                               const std::vector<MemberAxis>& axes,
                                                               const bem::Environment& environment,
                                                               const Vec3& reference_point);

/// Rebuilds the body totals from the force rows placed at the corrections' points plus the
/// corrections (the check that the decomposition is exact).
[[nodiscard]] MemberShare reassemble(const MemberFrequencyShares& shares, const std::vector<MomentCorrection>& corrections,
                                     const Vec3& reference_point);


}  // namespace tethys::hybrid
