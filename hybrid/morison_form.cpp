#include "hybrid/morison_form.hpp"

#include "bem/gauss_legendre.hpp"
#include "bem/incident_wave.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace tethys::hybrid {

namespace {

using cdouble = std::complex<double>;

// 8-point Gauss–Legendre on the segment: exact for polynomials of degree 15, and e^{kz} over a
// segment of k·length < 4 to better than 1e-9.
constexpr int gauss_n = 8;
struct Rule8 {
  std::vector<double> x, w;
  Rule8() { bem::gauss_legendre(gauss_n, x, w); }
};
const Rule8& rule8() {
  static const Rule8 rule;
  return rule;
}

}  // namespace

std::vector<MorisonForm> morison_forms(const MemberFrequencyShares& shares, const std::vector<MemberAxis>& axes,
                                       const bem::Environment& environment, const std::vector<double>& heading_deg) {
  std::vector<MorisonForm> out;
  const double rho = environment.rho, omega = shares.omega;
  std::vector<bem::IncidentWave> waves;
  for (const double beta : heading_deg) {
    waves.emplace_back(omega, shares.wavenumber, environment.depth, environment.g, beta * std::numbers::pi / 180);
  }
  for (const MemberShare& g : shares.groups) {
    const MemberAxis* axis = find_axis(axes, g.member);
    if (!axis || !g.has_axis) continue;
    struct {
      Vec3 a, b;
      double t_a, t_b;
    } seg{g.axis_a, g.axis_b, g.t_a, g.t_b};
    MorisonForm f;
    f.member = g.member;
    f.segment = g.segment;
    f.a = seg.a;
    f.b = seg.b;
    f.length = (seg.b - seg.a).norm();
    f.point = 0.5 * (seg.a + seg.b);
    if (!(f.length > 0)) continue;
    const Mat3& R = axis->frame;  // columns e1, e2, e3: local = Rᵀ global
    f.added_mass_per_length = R.transpose() * g.added_mass.topLeftCorner<3, 3>() * R / f.length;
    f.damping_per_length = R.transpose() * g.radiation_damping.topLeftCorner<3, 3>() * R / f.length;
    // Displaced volume and mean undisturbed acceleration along the segment by Gauss–Legendre.
    std::vector<Vec3c> mean_acceleration(waves.size(), Vec3c::Zero());
    const Rule8& rule = rule8();
    for (int q = 0; q < gauss_n; ++q) {
      const double s = 0.5 * (1 + rule.x[q]), w = 0.5 * rule.w[q];
      const double t = seg.t_a + s * (seg.t_b - seg.t_a);
      f.displaced_volume += w * f.length * axis->section_area(t);
      const Vec3 x = seg.a + s * (seg.b - seg.a);
      for (std::size_t b = 0; b < waves.size(); ++b) {
        mean_acceleration[b] += w * cdouble(0, omega) * waves[b].velocity(x);  // a = iω ∇φ_I
      }
    }
    const double area = f.displaced_volume / f.length;
    for (int k = 0; k < 3; ++k) f.ca(k) = f.added_mass_per_length(k, k) / (rho * area);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t b = 0; b < waves.size(); ++b) {
      const Vec3c force = R.transpose().cast<cdouble>() * g.excitation[b].head<3>() / f.length;
      const Vec3c acc = R.transpose().cast<cdouble>() * mean_acceleration[b];
      Vec3c cm;
      for (int k = 0; k < 3; ++k) {
        cm(k) = std::abs(acc(k)) < 1e-6 * acc.norm() ? cdouble(nan, nan) : force(k) / (rho * area * acc(k));
      }
      f.force_per_length.push_back(force);
      f.cm.push_back(cm);
    }
    out.push_back(std::move(f));
  }
  return out;
}

std::vector<MomentCorrection> moment_corrections(const MemberFrequencyShares& shares, const std::vector<MemberAxis>& axes,
                                                 const bem::Environment& environment, const Vec3& reference_point) {
  std::vector<MomentCorrection> out;
  for (const MemberShare& g : shares.groups) {
    MomentCorrection c;
    c.member = g.member;
    c.segment = g.segment;
    c.point = g.has_axis ? Vec3(0.5 * (g.axis_a + g.axis_b)) : reference_point;
    const Mat3 arm = cross_matrix(c.point - reference_point);  // arm · F = (point − ref) × F
    c.added_mass = g.added_mass.bottomRows<3>() - arm * g.added_mass.topRows<3>();
    c.radiation_damping = g.radiation_damping.bottomRows<3>() - arm * g.radiation_damping.topRows<3>();
    for (const Vec6c& x : g.excitation) c.excitation.push_back(x.tail<3>() - arm.cast<cdouble>() * x.head<3>());
    out.push_back(std::move(c));
  }
  return out;
}

MemberShare reassemble(const MemberFrequencyShares& shares, const std::vector<MomentCorrection>& corrections,
                       const Vec3& reference_point) {
  MemberShare total;
  total.member = -1;
  for (std::size_t k = 0; k < shares.groups.size(); ++k) {
    const MemberShare& g = shares.groups[k];
    const MomentCorrection& c = corrections.at(k);
    const Mat3 arm = cross_matrix(c.point - reference_point);
    if (total.excitation.empty()) total.excitation.assign(g.excitation.size(), Vec6c::Zero());
    total.added_mass.topRows<3>() += g.added_mass.topRows<3>();
    total.added_mass.bottomRows<3>() += arm * g.added_mass.topRows<3>() + c.added_mass;
    total.radiation_damping.topRows<3>() += g.radiation_damping.topRows<3>();
    total.radiation_damping.bottomRows<3>() += arm * g.radiation_damping.topRows<3>() + c.radiation_damping;
    for (std::size_t b = 0; b < g.excitation.size(); ++b) {
      total.excitation[b].head<3>() += g.excitation[b].head<3>();
      total.excitation[b].tail<3>() += arm.cast<cdouble>() * g.excitation[b].head<3>() + c.excitation[b];
    }
  }
  return total;
}

}  // namespace tethys::hybrid
