// The undisturbed incident wave of unit amplitude (Airy), e^{iωt} convention:
//   η = Re{ e^{i(ωt − k(x cos β + y sin β))} },  φ_I = (i g/ω) Z(z) e^{−ik(x cos β + y sin β)},
//   Z = e^{kz} (deep water) or cosh k(z+h)/cosh kh (WAMIT Theory Manual eq. 2.15).
#pragma once

#include "mesher/panel_mesh.hpp"

#include <complex>
#include <vector>

namespace tethys::bem {

class IncidentWave final {
 public:
  /// omega [rad/s], wavenumber k [1/m], depth h [m] (+inf = deep), g [m/s²], heading β [rad].
  IncidentWave(double omega, double wavenumber, double depth, double g, double heading_rad);
  /// Velocity potential φ_I at x [m²/s per m of wave amplitude].
  [[nodiscard]] std::complex<double> potential(const Vec3& x) const;
  /// ∇φ_I at x [m/s per m].
  [[nodiscard]] Eigen::Vector3cd velocity(const Vec3& x) const;

 private:
  double omega_, k_, h_, g_, cos_b_, sin_b_;
  bool deep_;
  // Z(z) and Z'(z)/k, overflow-free for large k h.
  void depth_factors(double z, double& Z, double& dZ) const;
};

/// Panel averages of φ_I and of n·∇φ_I by the given Gauss points (weights summing to the area).
struct PanelIncident {
  std::complex<double> potential, normal_velocity;
};
[[nodiscard]] PanelIncident panel_average(const IncidentWave& wave, const Panel& panel,
                                          const std::vector<QuadraturePoint>& points);

}  // namespace tethys::bem
