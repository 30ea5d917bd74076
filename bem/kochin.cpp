// Kochin functions and the far-field (energy-flux) radiation damping, deep water.
#include "bem/kochin.hpp"

#include <cmath>
#include <numbers>

namespace tethys::bem {

std::vector<std::complex<double>> kochin_function(const PanelMesh& mesh, const Eigen::VectorXcd& potential,
                                                  const Eigen::VectorXcd& normal_velocity, double K,
                                                  const std::vector<double>& theta_rad) {
  std::vector<std::complex<double>> H(theta_rad.size());
  // The Gauss points once, not once per direction (they were most of the cost).
  std::vector<std::vector<QuadraturePoint>> points(mesh.size());
  for (std::size_t i = 0; i < mesh.size(); ++i) points[i] = quadrature_points(mesh.panels[i], 2);
  for (std::size_t t = 0; t < theta_rad.size(); ++t) {
    const double c = std::cos(theta_rad[t]), s = std::sin(theta_rad[t]);
    std::complex<double> sum = 0;
    for (std::size_t i = 0; i < mesh.size(); ++i) {
      const Panel& p = mesh.panels[i];
      for (const QuadraturePoint& q : points[i]) {
        const std::complex<double> E = std::exp(std::complex<double>(K * q.point.z(), K * (q.point.x() * c + q.point.y() * s)));
        const std::complex<double> dE = E * std::complex<double>(K * p.normal.z(), K * (p.normal.x() * c + p.normal.y() * s));
        sum += q.weight * (potential(static_cast<Eigen::Index>(i)) * dE - normal_velocity(static_cast<Eigen::Index>(i)) * E);
      }
    }
    H[t] = sum;
  }
  return H;
}

Mat6 far_field_radiation_damping(const PanelMesh& mesh, const FrequencyResult& result, double rho, double g,
                                 const Vec3& reference_point, int n_theta) {
  const double omega = result.omega, K = omega * omega / g;
  std::vector<double> theta(n_theta);
  for (int t = 0; t < n_theta; ++t) theta[t] = 2 * std::numbers::pi * t / n_theta;
  std::vector<std::vector<std::complex<double>>> H(6);
  for (int j = 0; j < 6; ++j) {
    Eigen::VectorXcd sigma(static_cast<Eigen::Index>(mesh.size()));
    for (std::size_t i = 0; i < mesh.size(); ++i) {
      const Panel& p = mesh.panels[i];
      const Vec3 m = (p.centroid - reference_point).cross(p.normal);
      sigma(static_cast<Eigen::Index>(i)) = j < 3 ? p.normal(j) : m(j - 3);
    }
    H[j] = kochin_function(mesh, result.radiation_potential.col(j), sigma, K, theta);
  }
  Mat6 B = Mat6::Zero();
  const double dtheta = 2 * std::numbers::pi / n_theta;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      double sum = 0;
      for (int t = 0; t < n_theta; ++t) sum += (H[i][t] * std::conj(H[j][t])).real();
      B(i, j) = rho * omega * K / (4 * std::numbers::pi) * sum * dtheta;
    }
  }
  return B;
}

}  // namespace tethys::bem
