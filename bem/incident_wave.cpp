// Airy incident wave potential and velocity (see the header for the convention).
#include "bem/incident_wave.hpp"

#include <cmath>
#include <limits>

namespace tethys::bem {

IncidentWave::IncidentWave(double omega, double wavenumber, double depth, double g, double heading_rad)
    : omega_(omega), k_(wavenumber), h_(depth), g_(g), cos_b_(std::cos(heading_rad)), sin_b_(std::sin(heading_rad)),
      deep_(!(depth < std::numeric_limits<double>::infinity())) {}

void IncidentWave::depth_factors(double z, double& Z, double& dZ) const {
  if (deep_) {
    Z = dZ = std::exp(k_ * z);
    return;
  }
  // cosh k(z+h)/cosh kh = e^{kz} (1 + e^{−2k(z+h)}) / (1 + e^{−2kh}); sinh likewise.
  const double ez = std::exp(k_ * z), a = std::exp(-2 * k_ * (z + h_)), b = std::exp(-2 * k_ * h_);
  Z = ez * (1 + a) / (1 + b);
  dZ = ez * (1 - a) / (1 + b);
}

std::complex<double> IncidentWave::potential(const Vec3& x) const {
  double Z, dZ;
  depth_factors(x.z(), Z, dZ);
  const double phase = -k_ * (x.x() * cos_b_ + x.y() * sin_b_);
  return std::complex<double>(0, g_ / omega_) * Z * std::polar(1.0, phase);
}

Eigen::Vector3cd IncidentWave::velocity(const Vec3& x) const {
  double Z, dZ;
  depth_factors(x.z(), Z, dZ);
  const double phase = -k_ * (x.x() * cos_b_ + x.y() * sin_b_);
  const std::complex<double> e = std::complex<double>(0, g_ / omega_) * std::polar(1.0, phase);
  const std::complex<double> ik(0, k_);
  return {-ik * cos_b_ * Z * e, -ik * sin_b_ * Z * e, k_ * dZ * e};
}

PanelIncident panel_average(const IncidentWave& wave, const Panel& panel, const std::vector<QuadraturePoint>& points) {
  std::complex<double> phi = 0, dn = 0;
  // n·∇φ_I with the real normal first: Eigen's dot() conjugates its first argument.
  for (const QuadraturePoint& q : points) {
    phi += q.weight * wave.potential(q.point);
    dn += q.weight * panel.normal.cast<std::complex<double>>().dot(wave.velocity(q.point));
  }
  return {phi / panel.area, dn / panel.area};
}

}  // namespace tethys::bem
