// Transfer functions derived from the RAOs: motion, velocity and acceleration of a body point;
// relative vertical motion (air gap) at a deck point against the undisturbed incident wave (the
// sea-state statistics use the BEM's field-point crest instead where they have it,
// surface_elevation.hpp); axial tension of each tether.
// docs/motion_theory.md §11.
#pragma once

#include "motion/rao.hpp"
#include "motion/tethers.hpp"

#include <complex>
#include <string>
#include <vector>

namespace tethys::motion {

/// Displacement of a body point at arm r from the reference point: ξ_t + ξ_θ × r [m/m].
[[nodiscard]] Vec3c point_motion(const Vec6c& xi, const Vec3& arm);
/// iω × point_motion [m/s per m].
[[nodiscard]] Vec3c point_velocity(const Vec6c& xi, const Vec3& arm, double omega);
/// −ω² × point_motion [m/s² per m].
[[nodiscard]] Vec3c point_acceleration(const Vec6c& xi, const Vec3& arm, double omega);

/// Relative vertical motion at a deck point `point` [m] (horizontal position used for the wave):
/// r = η_I(x, y) − w_z, with η_I = e^{−ik(x cos β + y sin β)} the undisturbed elevation and w_z the
/// point's vertical motion. Air gap = still-water clearance − r (r > 0 closes the gap) [m/m].
[[nodiscard]] std::complex<double> relative_vertical_motion(const Vec6c& xi, const Vec3& point, const Vec3& origin,
                                                            double omega, double heading_deg,
                                                            const bem::Environment& environment);

/// A named point for the transfer-function table (at the static-offset position) [m].
struct ResponsePoint {
  std::string name;
  Vec3 point{Vec3::Zero()};
};

/// Transfer functions of many responses for all headings and frequencies of a RaoResult.
struct ResponseTable {
  std::vector<std::string> response;    ///< names, e.g. "deck:motion_x", "T1:tension"
  std::vector<std::string> unit;        ///< per response, per metre of wave amplitude
  std::vector<double> omega;            ///< [rad/s]
  std::vector<double> heading_deg;
  /// value[h][k][r]: heading h, frequency k, response r.
  std::vector<std::vector<std::vector<std::complex<double>>>> value;
};

/// The six RAOs ("surge".."yaw"), then for each of `points` the motion, velocity and acceleration in
/// x, y, z ("P:motion_x", "P:velocity_x", "P:acceleration_x", ...), the relative vertical motion at
/// each of `deck_points` ("D:relative_vertical_motion"), and each tether's axial tension ("T:tension",
/// via tension_sensitivity at `states`, `pose`).
[[nodiscard]] ResponseTable transfer_functions(const RaoResult& raos, const Vec3& origin,
                                               const std::vector<ResponsePoint>& points,
                                               const std::vector<ResponsePoint>& deck_points,
                                               const std::vector<Tether>& tethers,
                                               const std::vector<TetherState>& states, const Pose& pose,
                                               const Vec3& ref, const bem::Environment& environment);

}  // namespace tethys::motion
