// The free-surface elevation at the air-gap points from the BEM's field points: the incident wave
// amplified by diffraction and by the waves the body radiates as it moves, at any frequency and
// heading of a sea state (interpolated from the solved ones). docs/motion_theory.md §17.
#pragma once

#include "bem/results.hpp"
#include "motion/model.hpp"

#include <complex>
#include <string>
#include <vector>

namespace tethys::bem {
struct FieldPointResult;
}

namespace tethys::motion {

/// The field-point elevations of one solved frequency, per unit wave amplitude, e^{iωt}.
struct SurfaceElevationFrequency {
  double omega{0};                ///< [rad/s]
  Eigen::MatrixXcd diffraction;   ///< points × headings: η_I + η_S of the body held fixed [m/m]
  Eigen::MatrixXcd incident;      ///< points × headings: η_I alone [m/m]
  Eigen::MatrixXcd radiation;     ///< points × 6: η_j per unit amplitude of mode j [m/m, m/rad]
};

/// From the BEM's field-point potentials at z = 0 (bem::BemSolver::field_points): η = −(iω/g) φ,
/// the radiated part per unit motion −(iω/g)(iω) φ_j = (ω²/g) φ_j (φ_j is per unit velocity).
[[nodiscard]] SurfaceElevationFrequency surface_elevation_frequency(const bem::FieldPointResult& field, double omega,
                                                                    double g);

/// Elevation transfer functions at a set of points (x, y, 0) for the solved frequencies and headings.
/// Points the BEM could not give (inside or too near the hull) are marked unavailable; their
/// elevation is the incident wave alone.
class SurfaceElevations final {
 public:
  SurfaceElevations() = default;
  /// `points` [m] at z = 0; `available[p]` false for a point without BEM values (its rows in the
  /// frequencies are ignored); `frequencies` any order, distinct ω. Throws std::invalid_argument for
  /// matrices of the wrong shape.
  SurfaceElevations(std::vector<Vec3> points, std::vector<bool> available, std::vector<double> heading_deg,
                    std::vector<SurfaceElevationFrequency> frequencies, const bem::Environment& environment);

  [[nodiscard]] bool empty() const { return frequencies_.empty(); }
  [[nodiscard]] std::size_t size() const { return points_.size(); }
  [[nodiscard]] const Vec3& point(std::size_t p) const { return points_[p]; }
  [[nodiscard]] bool available(std::size_t p) const { return !frequencies_.empty() && available_[p]; }

  /// The total elevation η = η_I + η_S + Σ_j η_j ξ_j at point p [m/m] for the motions ξ (per unit
  /// wave amplitude) at ω, heading β. The scattered part is interpolated as the ratio
  /// (η_I + η_S)/η_I (smooth in ω: the incident phase e^{−ik(x cos β + y sin β)} is taken out and put
  /// back exactly at ω), the radiated η_j linearly in real and imaginary parts, both linearly in
  /// heading (motion/interpolation.hpp); the nearest solved frequency outside the solved range.
  /// An unavailable point gives η_I alone. Throws InputError for a heading outside the solved ones.
  [[nodiscard]] std::complex<double> elevation(std::size_t p, double omega, double heading_deg, const Vec6c& xi) const;
  /// |η_I + η_S| / |η_I| of the fixed body at the solved frequency f and heading b: the crest
  /// amplification factor [-] (1 for an unavailable point).
  [[nodiscard]] double amplification(std::size_t p, std::size_t f, std::size_t b) const;
  [[nodiscard]] const std::vector<double>& omega() const { return omega_; }

 private:
  std::vector<Vec3> points_;
  std::vector<bool> available_;
  std::vector<double> heading_deg_, omega_;
  std::vector<SurfaceElevationFrequency> frequencies_;  ///< sorted by ω
  bem::Environment environment_;
};

}  // namespace tethys::motion
