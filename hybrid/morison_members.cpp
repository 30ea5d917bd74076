#include "hybrid/morison_members.hpp"

#include "bem/gauss_legendre.hpp"
#include "bem/incident_wave.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tethys::hybrid {

namespace {

using cdouble = std::complex<double>;

}  // namespace

std::vector<MemberShare> morison_member_shares(const std::vector<MemberAxis>& axes, double omega, double wavenumber,
                                               const bem::Environment& environment, const Vec3& reference_point,
                                               const std::vector<double>& heading_deg) {
  std::vector<MemberShare> out;
  std::vector<bem::IncidentWave> waves;
  for (const double beta : heading_deg) {
    waves.emplace_back(omega, wavenumber, environment.depth, environment.g, beta * std::numbers::pi / 180);
  }
  const double rho = environment.rho;
  for (const MemberAxis& axis : axes) {
    if (!axis.morison_only) continue;
    const WettedAxis wet = wetted_part(axis, environment.depth);
    if (!wet.wetted()) continue;
    // 16 points, or 4 per wavelength along the member if more (the wave varies as e^{-ik·x}).
    const int n = std::clamp(static_cast<int>(std::ceil(4 * wavenumber * wet.length / (2 * std::numbers::pi))), 16, 256);
    std::vector<double> gx, gw;
    bem::gauss_legendre(n, gx, gw);
    const Vec3 e1 = axis.frame.col(0);
    const Mat3 normal_projector = Mat3::Identity() - e1 * e1.transpose();
    MemberShare share;
    share.member = axis.id;
    share.excitation.assign(waves.size(), Vec6c::Zero());
    share.has_axis = true;
    share.axis_a = wet.a;
    share.axis_b = wet.b;
    share.t_a = wet.t_a;
    share.t_b = wet.t_b;
    for (int q = 0; q < n; ++q) {
      const double s = 0.5 * (1 + gx[static_cast<std::size_t>(q)]);
      const double ds = 0.5 * gw[static_cast<std::size_t>(q)] * wet.length;
      const Vec3 x = wet.a + s * (wet.b - wet.a);
      const double area = axis.section_area(wet.t_a + s * (wet.t_b - wet.t_a));
      Eigen::Matrix<double, 3, 6> J;
      const Vec3 r = x - reference_point;
      J << Mat3::Identity(), -cross_matrix(r);  // velocity at x = U + Ω × r = U − r × Ω
      share.added_mass += rho * axis.ca * area * ds * J.transpose() * normal_projector * J;
      for (std::size_t b = 0; b < waves.size(); ++b) {
        const Eigen::Vector3cd acceleration = cdouble(0, omega) * waves[b].velocity(x);
        share.excitation[b] += rho * (1 + axis.ca) * area * ds * J.transpose().cast<cdouble>() *
                               (normal_projector.cast<cdouble>() * acceleration);
      }
    }
    out.push_back(std::move(share));
  }
  return out;
}

}  // namespace tethys::hybrid
