// Far-field mean drift force (see drift.hpp). The far field of the finite-depth Green function is
// its propagating mode, G ~ −iπ c0 H0^(2)(k0 R) with c0 = C cosh k0(z+h) cosh k0(ζ+h), so that at
// z = 0 the outgoing elevation of a body-surface solution (φ, σ = ∂φ/∂n) is
//   η_d ~ a(θ) e^{−ik0R}/√R,  a = −(ω/4g) √(2/(π k0)) e^{iπ/4} C' H(θ),
//   H(θ) = ∫ (φ ∂E/∂n − σ E) dS,  E = (e^{k0ζ} + e^{−k0(ζ+2h)}) e^{ik0(ξ cos θ + η sin θ)},
// C' = (k0+K)(1 + e^{−2k0h})/Dn'(k0), Dn' = 1 − e^{−2k0h} + 2h(k0+K)e^{−2k0h} (deep water: C' = 2K,
// E = e^{Kζ}…), written overflow-free for large k0 h.
#include "bem/drift.hpp"

#include "bem/incident_wave.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace tethys::bem {

MeanDrift far_field_mean_drift(const PanelMesh& hull, const FrequencyResult& result, const Environment& env,
                               const std::vector<double>& heading_deg, const Vec3& reference_point,
                               const std::vector<Vec6c>& motions, int n_theta) {
  using cdouble = std::complex<double>;
  const double pi = std::numbers::pi;
  const double omega = result.omega, K = omega * omega / env.g, k = result.wavenumber;
  const bool deep = env.infinite_depth();
  const double h = deep ? 0.0 : env.depth;
  const double a2 = deep ? 0.0 : std::exp(-2 * k * h);
  const double Cp = deep ? 2 * K : (k + K) * (1 + a2) / (1 - a2 + 2 * h * (k + K) * a2);
  const cdouble amplitude = -(omega / (4 * env.g)) * std::sqrt(2 / (pi * k)) * std::polar(1.0, pi / 4) * Cp;
  const double cg_over_c = deep ? 0.5 : 0.5 * (1 + 2 * k * h / std::sinh(2 * k * h));
  const std::size_t n = hull.size();
  MeanDrift out;
  for (std::size_t b = 0; b < heading_deg.size(); ++b) {
    const double beta = heading_deg[b] * pi / 180;
    const IncidentWave wave(omega, k, env.depth, env.g, beta);
    // Disturbance (scattered + radiated) potential and normal velocity per panel.
    std::vector<cdouble> phi(n), sigma(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Panel& p = hull.panels[i];
      const PanelIncident mean = panel_average(wave, p, quadrature_points(p, 2));
      const Eigen::Index ii = static_cast<Eigen::Index>(i);
      phi[i] = result.diffraction_potential(ii, static_cast<Eigen::Index>(b)) - mean.potential;
      sigma[i] = -mean.normal_velocity;
      if (!motions.empty()) {
        const Vec3 m = (p.centroid - reference_point).cross(p.normal);
        const double nj[6] = {p.normal.x(), p.normal.y(), p.normal.z(), m.x(), m.y(), m.z()};
        for (int j = 0; j < 6; ++j) {
          const cdouble velocity = cdouble(0, omega) * motions[b](j);
          phi[i] += velocity * result.radiation_potential(ii, j);
          sigma[i] += velocity * nj[j];
        }
      }
    }
    double fx = 0, fy = 0, mz = 0;
    cdouble dH_beta = 0;  // H'(β), for the incident-wave term of the yaw moment
    for (int t = 0; t <= n_theta; ++t) {
      // t = n_theta: the heading itself, for H'(β) only.
      const double theta = t < n_theta ? 2 * pi * t / n_theta : beta, c = std::cos(theta), s = std::sin(theta);
      cdouble H = 0, dH = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const Panel& p = hull.panels[i];
        for (const QuadraturePoint& q : quadrature_points(p, 2)) {
          const double zeta = q.point.z();
          const double up = std::exp(k * zeta), down = deep ? 0.0 : std::exp(-k * (zeta + 2 * h));
          const cdouble phase = std::polar(1.0, k * (q.point.x() * c + q.point.y() * s));
          const cdouble E = (up + down) * phase;
          const cdouble dE = (cdouble(0, k * (p.normal.x() * c + p.normal.y() * s)) * (up + down) + k * p.normal.z() * (up - down)) * phase;
          H += q.weight * (phi[i] * dE - sigma[i] * E);
          // dH/dθ: ∂/∂θ of the phase is ik(−ξ sin θ + η cos θ); ∂(n·∇E)/∂θ adds ik(−n_x sin θ + n_y cos θ).
          const cdouble d_phase(0, k * (-q.point.x() * s + q.point.y() * c));
          const cdouble d_dE = dE * d_phase + cdouble(0, k * (-p.normal.x() * s + p.normal.y() * c)) * (up + down) * phase;
          dH += q.weight * (phi[i] * d_dE - sigma[i] * E * d_phase);
        }
      }
      if (t == n_theta) {
        dH_beta = dH;
        break;
      }
      const double a_sq = std::norm(amplitude * H);
      fx += a_sq * (std::cos(beta) - c);
      fy += a_sq * (std::sin(beta) - s);
      mz += (amplitude * dH * std::conj(amplitude * H)).imag();
    }
    const double dtheta = 2 * pi / n_theta;
    const double scale = 0.5 * env.rho * env.g * cg_over_c * dtheta;  // ½ ρ g (c_g/c) dθ
    const double surge = scale * fx, sway = scale * fy;
    // Newman (1967) yaw moment about the origin (drift.hpp), then about the reference point.
    const double yaw_origin = -0.5 * env.rho * (env.g / (k * k)) * cg_over_c *
                              (-k * mz * dtheta + 2 * std::sqrt(2 * pi * k) * (std::polar(1.0, pi / 4) * amplitude * dH_beta).real());
    out.surge.push_back(surge);
    out.sway.push_back(sway);
    out.yaw.push_back(yaw_origin - reference_point.x() * sway + reference_point.y() * surge);
  }
  return out;
}

}  // namespace tethys::bem
