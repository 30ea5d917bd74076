// Field-point response of the fixed and the floating body (see the header).
#include "bem/field_point_response.hpp"

#include <cmath>

namespace tethys::bem {

FieldPointResponse field_point_response(const FieldPointResult& field, double omega, const std::vector<Vec3>& points,
                                        const Environment& environment, const std::vector<Vec6c>& motions) {
  using cdouble = std::complex<double>;
  FieldPointResponse r;
  r.omega = omega;
  r.points = points;
  const Eigen::Index np = static_cast<Eigen::Index>(points.size()), nh = field.diffraction_potential.cols();
  for (const Vec3& x : points) r.on_free_surface.push_back(std::abs(x.z()) <= 1e-9);
  const cdouble iw(0, omega);
  auto fill = [&](const Eigen::MatrixXcd& phi, const std::array<Eigen::MatrixXcd, 3>& velocity, Eigen::MatrixXcd& eta,
                  Eigen::MatrixXcd& pressure, std::array<Eigen::MatrixXcd, 3>& v) {
    eta = Eigen::MatrixXcd::Zero(np, nh);
    for (Eigen::Index q = 0; q < np; ++q) {
      if (r.on_free_surface[static_cast<std::size_t>(q)]) eta.row(q) = (-iw / environment.g) * phi.row(q);
    }
    pressure = (-iw * environment.rho) * phi;
    v = velocity;
  };
  fill(field.diffraction_potential, field.diffraction_velocity, r.elevation, r.pressure, r.velocity);
  if (motions.empty()) return r;
  // Radiated part: Σ_j (iω ξ_j) φ_j per heading.
  Eigen::MatrixXcd velocities(6, nh);
  for (Eigen::Index b = 0; b < nh; ++b) velocities.col(b) = iw * motions[static_cast<std::size_t>(b)];
  const Eigen::MatrixXcd phi = field.diffraction_potential + field.radiation_potential * velocities;
  std::array<Eigen::MatrixXcd, 3> v;
  for (int c = 0; c < 3; ++c) v[c] = field.diffraction_velocity[c] + field.radiation_velocity[c] * velocities;
  fill(phi, v, r.elevation_floating, r.pressure_floating, r.velocity_floating);
  return r;
}

}  // namespace tethys::bem
