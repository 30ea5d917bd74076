// Near-field mean drift by pressure integration (see the header and docs/theory.md §11).
// Derivation (Ogilvie 1983 §4; Pinkster 1980 ch. 2): F = −∫∫_{S(t)} p n' dS on the instantaneous
// wetted surface, expanded about the mean surface S0 for a body point x displaced to
// x + X + X⁽²⁾ (X = ξ + α × r, X⁽²⁾ = R⁽²⁾ r, r = x − x_r) with normal n' = R n, R = I + [α]× + R⁽²⁾,
// and p = −ρg z − ρΦ_t − ½ρ|∇Φ|². The second-order mean part is the sum of
//   the waterline strip between the body's waterline and the wave, −½ρg ζ_r² per unit length,
//   the quadratic pressure −½ρ|∇Φ|², the first-order pressure's change −ρ X·∇Φ_t and the
//   hydrostatic −ρg X₃⁽²⁾ at the displaced point, the first-order pressure on the rotated normal
//   α × F₁ (F₁ = −∫∫ p⁽¹⁾ n dS over S0, p⁽¹⁾ = −ρg X₃ − ρΦ_t), and the rotated hydrostatic force
//   R⁽²⁾ F₀ (F₀ = ρg ∫∫ z n dS).
// Pinkster writes the rotation terms as α × (M ẍ_G) with the first-order equation of motion; α × F₁
// is the same physics without needing the mass (F₁ = M ẍ_G − α × F₀ with F₀ the buoyancy) and also
// holds for a moored or tethered body. R⁽²⁾ = ½[α]×² (rotation vector), whose mean is
// ½·½ Re{α (α*·v) − |α|² v} applied to v; another parametrisation of the rotation changes R⁽²⁾ by
// an antisymmetric part that is a second-order rotation of the body, which the mean force excludes.
#include "bem/near_field_drift.hpp"

#include "bem/incident_wave.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace tethys::bem {
namespace {

using cdouble = std::complex<double>;
using Vec3c = Eigen::Vector3cd;

// a × b of complex vectors, written out: Eigen's cross() conjugates its result for complex
// scalars (OrthoMethods.h), which silently conjugated the displacements X = ξ + α × r.
Vec3c cross(const Vec3c& a, const Vec3c& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(), a.x() * b.y() - a.y() * b.x()};
}

// Mean of a(t) × b(t) for a(t) = Re{a e^{iωt}}, b(t) = Re{b e^{iωt}}: ½ Re{a × b*}.
Vec3 mean_cross(const Vec3c& a, const Vec3c& b) { return 0.5 * cross(a, b.conjugate()).real(); }

// Mean of R⁽²⁾(t) v = ½ α(t) × (α(t) × v) for the real vector v.
Vec3 mean_second_order_rotation(const Vec3c& alpha, const Vec3& v) {
  const cdouble alpha_conj_dot_v = (alpha.conjugate().array() * v.cast<cdouble>().array()).sum();  // α*·v
  return 0.25 * ((alpha * alpha_conj_dot_v).real() - alpha.squaredNorm() * v);
}

}  // namespace

std::vector<Vec6> near_field_mean_drift(const PanelMesh& hull, const SurfaceGradient& gradient,
                                        const FrequencyResult& result, const Environment& env,
                                        const std::vector<double>& heading_deg, const Vec3& reference_point,
                                        const std::vector<Vec6c>& motions) {
  const double pi = std::numbers::pi, rho = env.rho, g = env.g, omega = result.omega;
  const cdouble iw(0, omega);
  const Eigen::Index n = static_cast<Eigen::Index>(hull.size());
  // Waterline edges: both ends at z = 0 (to 1e-6 of the body size).
  double size = 0;
  for (const Panel& p : hull.panels) size = std::max(size, p.centroid.cwiseAbs().maxCoeff() + p.diameter);
  const double on_surface = 1e-6 * size;
  struct WaterlineEdge {
    Eigen::Index panel;
    Vec3 midpoint;
    double length;
  };
  std::vector<WaterlineEdge> waterline;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& p = hull.panels[i];
    for (int v = 0; v < p.vertex_count; ++v) {
      const Vec3& a = p.vertices[v];
      const Vec3& b = p.vertices[(v + 1) % p.vertex_count];
      if (std::abs(a.z()) < on_surface && std::abs(b.z()) < on_surface && (b - a).norm() > on_surface) {
        waterline.push_back({i, 0.5 * (a + b), (b - a).norm()});
      }
    }
  }
  // The hydrostatic force and moment of the mean wetted surface, F₀ = ρg ∫∫ z n dS (exact per
  // flat panel at its centroid: the pressure is linear).
  Vec3 F0 = Vec3::Zero(), M0 = Vec3::Zero();
  for (const Panel& p : hull.panels) {
    F0 += rho * g * p.centroid.z() * p.area * p.normal;
    M0 += rho * g * p.centroid.z() * p.area * (p.centroid - reference_point).cross(p.normal);
  }
  std::vector<Vec6> out;
  for (std::size_t b = 0; b < heading_deg.size(); ++b) {
    const IncidentWave wave(omega, result.wavenumber, env.depth, g, heading_deg[b] * pi / 180);
    const bool moving = !motions.empty();
    const Vec3c xi = moving ? Vec3c(motions[b].head<3>()) : Vec3c::Zero();
    const Vec3c alpha = moving ? Vec3c(motions[b].tail<3>()) : Vec3c::Zero();
    auto displacement = [&](const Vec3& x) -> Vec3c { return xi + cross(alpha, (x - reference_point).cast<cdouble>()); };
    // Disturbance (scattered + radiated) potential per panel: its tangential gradient by least
    // squares; the incident wave's gradient is known exactly.
    Eigen::VectorXcd total(n), disturbance(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Panel& p = hull.panels[i];
      const PanelIncident mean = panel_average(wave, p, quadrature_points(p, 2));
      cdouble radiated = 0;
      if (moving) {
        for (int j = 0; j < 6; ++j) radiated += iw * motions[b](j) * result.radiation_potential(i, j);
      }
      total(i) = result.diffraction_potential(i, static_cast<Eigen::Index>(b)) + radiated;
      disturbance(i) = total(i) - mean.potential;
    }
    const std::vector<Vec3c> grad_disturbance = gradient.tangential(disturbance);
    Vec3 F = Vec3::Zero(), M = Vec3::Zero();
    Vec3c F1 = Vec3c::Zero(), M1 = Vec3c::Zero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const Panel& p = hull.panels[i];
      const Vec3 r = p.centroid - reference_point, rn = r.cross(p.normal);
      const Vec3c X = displacement(p.centroid);
      // ∇φ = tangential part of ∇φ_I + ∇_t φ_disturbance + n ∂φ/∂n, ∂φ/∂n = iω ξ·n_j (the body
      // boundary condition of the total potential).
      const Vec3c n_c = p.normal.cast<cdouble>();
      const Vec3c grad_incident = wave.velocity(p.centroid);
      // (Sums written out: Eigen's dot() would conjugate the complex motions.)
      cdouble vn = 0;
      if (moving) vn = iw * ((xi.array() * n_c.array()).sum() + (alpha.array() * rn.cast<cdouble>().array()).sum());
      const cdouble incident_normal = (n_c.array() * grad_incident.array()).sum();
      const Vec3c v = grad_incident - n_c * incident_normal + grad_disturbance[i] + n_c * vn;
      // Quadratic pressure −½ρ|∇Φ|², mean −¼ρ|∇φ|²; force −∫ p n.
      const double quadratic = 0.25 * rho * v.squaredNorm();
      // −ρ X·∇Φ_t at the displaced point, mean −½ρ Re{X·(iω∇φ)*}; X³⁽²⁾ hydrostatic.
      const double gradient_term = 0.5 * rho * ((X.array() * (iw * v).conjugate().array()).sum()).real();
      const double hydrostatic_2 = rho * g * mean_second_order_rotation(alpha, r).z();
      const double sum = (quadratic + gradient_term + hydrostatic_2) * p.area;
      F += sum * p.normal;
      M += sum * rn;
      // First-order pressure on S0 (hydrostatic part of the displacement included).
      const cdouble p1 = -rho * g * X.z() - iw * rho * total(i);
      F1 -= p1 * p.area * n_c;
      M1 -= p1 * p.area * rn.cast<cdouble>();
    }
    // Waterline strip: horizontal force ½ρg ζ_r² per unit length on the vertical projection; with
    // the panel normal n, n/|n_h| has that horizontal part for a flared side too.
    for (const WaterlineEdge& e : waterline) {
      const Panel& p = hull.panels[e.panel];
      const double nh = p.normal.head<2>().norm();
      if (nh < 1e-6) continue;
      const Vec3 offset = e.midpoint - p.centroid;
      const cdouble phi = wave.potential(e.midpoint) + disturbance(e.panel) +
                          (grad_disturbance[e.panel].array() * offset.cast<cdouble>().array()).sum();
      const cdouble zeta = cdouble(0, -omega / g) * phi;
      const cdouble zeta_r = zeta - displacement(e.midpoint).z();
      const double strip = -0.25 * rho * g * std::norm(zeta_r) * e.length / nh;
      F += strip * p.normal;
      M += strip * (e.midpoint - reference_point).cross(p.normal);
    }
    // Rotation terms.
    if (moving) {
      F += mean_cross(alpha, F1) + mean_second_order_rotation(alpha, F0);
      M += mean_cross(xi, F1) + mean_cross(alpha, M1) + mean_cross(xi, cross(alpha, F0.cast<cdouble>())) +
           mean_second_order_rotation(alpha, M0);
    }
    Vec6 drift;
    drift << F, M;
    out.push_back(drift);
  }
  return out;
}

}  // namespace tethys::bem
