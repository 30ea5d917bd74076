// Wave-drift damping: the change of the mean drift force with a slow body velocity, from the
// zero-speed drift coefficients alone by Aranha's (1994) formula — the slow-drift damping that
// decides the surge/sway resonance of a moored or tethered platform.
#pragma once

#include "bem/results.hpp"

#include <vector>

namespace tethys::bem {

/// B_ij = −∂F̄_i/∂U_j at U = 0 [N s/m per m² of wave amplitude squared; yaw row N s per m²] for
/// i = surge, sway, yaw (rows 0, 1, 2) and a slow body velocity U_j along x, y (columns 0, 1).
using DriftDampingMatrix = Eigen::Matrix<double, 3, 2>;

/// Aranha's formula below for one load component i at one (ω, β): the row (B_i1, B_i2) from the
/// drift F̄_i, ∂F̄_i/∂ω and ∂F̄_i/∂β [per rad] however they were obtained (the table differences
/// of wave_drift_damping below, or motion's interpolant over a sea state's spectrum: the one
/// implementation of the formula both use). `omega` [rad/s], `heading_rad` [rad], `g` [m/s²].
[[nodiscard]] Eigen::Vector2d aranha_damping_row(double omega, double heading_rad, double drift, double d_domega,
                                                 double d_dheading, double g);

/// Aranha (1994, J. Fluid Mech. 275) for deep water: a body moving slowly with velocity U in waves
/// of frequency ω, heading β, sees F̄(ω, β; U) = (1 − 4τ cos β) F̄(ω − kU cos β, β + 2τ sin β; 0),
/// τ = Uω/g (the encounter frequency and the direction of the wave rays relative to the body), so
///   B_i1 = (ω/g) [4 cos β F̄_i + ω cos β ∂F̄_i/∂ω − 2 sin β ∂F̄_i/∂β],
///   B_i2 = (ω/g) [4 sin β F̄_i + ω sin β ∂F̄_i/∂ω + 2 cos β ∂F̄_i/∂β]
/// (at β = 0: B_11 = (ω/g)(4F̄_1 + ω ∂F̄_1/∂ω), Clark, Malenica & Molin 1993).
/// `omega` [rad/s] (at least 2, distinct, any order), `heading_deg`, `drift[f][b]` the mean drift
/// (Vec6: components 0, 1, 5 used) at omega[f], heading b. ∂/∂ω by 3-point differences on the
/// (possibly uneven) grid, one-sided 3-point at its ends (2-point with two frequencies); ∂/∂β likewise over the headings, periodically when
/// they are evenly spaced round the full circle, and left out (0) with a single heading.
/// Returns damping[f][b]. Throws std::invalid_argument for fewer than 2 frequencies or a ragged table.
[[nodiscard]] std::vector<std::vector<DriftDampingMatrix>> wave_drift_damping(
    const std::vector<double>& omega, const std::vector<double>& heading_deg,
    const std::vector<std::vector<Vec6>>& drift, double g);

}  // namespace tethys::bem
