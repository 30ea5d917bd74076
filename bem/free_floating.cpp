// The 6×6 motion solve of a freely floating body and the equilibrium body's matrices (see the header).
#include "bem/free_floating.hpp"

#include <Eigen/LU>

#include <stdexcept>
#include <string>

namespace tethys::bem {

std::vector<Vec6c> free_floating_motions(const FrequencyResult& result, const Mat6& mass, const Mat6& stiffness,
                                         const Mat6& extra_damping) {
  using cdouble = std::complex<double>;
  const double w = result.omega;
  const Eigen::Matrix<cdouble, 6, 6> system = (-w * w * (mass + result.added_mass) + stiffness).cast<cdouble>() +
                                              cdouble(0, w) * (result.radiation_damping + extra_damping).cast<cdouble>();
  const Eigen::FullPivLU<Eigen::Matrix<cdouble, 6, 6>> lu(system);
  if (!lu.isInvertible()) {
    throw std::runtime_error("the 6x6 equations of motion are singular at omega = " + std::to_string(w) +
                             " rad/s (a mode with neither mass nor stiffness)");
  }
  std::vector<Vec6c> motions;
  motions.reserve(result.excitation_diffraction.size());
  for (const Vec6c& x : result.excitation_diffraction) motions.push_back(lu.solve(x));
  return motions;
}

EquilibriumBody equilibrium_body(double displaced_volume, const Vec3& cog, const Vec3& gyration,
                                 const Vec3& reference_point, const Environment& environment) {
  EquilibriumBody body;
  const double m = environment.rho * displaced_volume;
  body.mass = m;
  const Vec3 r = cog - reference_point;
  Eigen::Matrix3d skew;
  skew << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) inertia(i, i) = m * gyration(i) * gyration(i);
  // WAMIT User Manual eq. 3.9: [[m I, −m[r]×], [m[r]×, I_G − m[r]×[r]×]].
  body.mass_matrix.topLeftCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  body.mass_matrix.topRightCorner<3, 3>() = -m * skew;
  body.mass_matrix.bottomLeftCorner<3, 3>() = m * skew;
  body.mass_matrix.bottomRightCorner<3, 3>() = inertia - m * skew * skew;
  const double mg = m * environment.g;
  body.gravity_stiffness(3, 3) = -mg * r.z();
  body.gravity_stiffness(4, 4) = -mg * r.z();
  body.gravity_stiffness(3, 5) = mg * r.x();
  body.gravity_stiffness(4, 5) = mg * r.y();
  return body;
}

}  // namespace tethys::bem
