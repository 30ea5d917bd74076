// Oran (1983) continuous-tether analysis (see oran.hpp, docs/motion_theory.md §4).
#include "motion/oran.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace tethys::motion {
namespace {

constexpr double pi = std::numbers::pi;

/// 2π/ω, with ω = 0 → +inf and ω = +inf → 0.
double period(double omega) { return omega > 0 ? 2 * pi / omega : std::numeric_limits<double>::infinity(); }

/// One principal mode: mode mass M (platform plus added), stiffness K, continuous mass Mt of the
/// tethers in that mode (Oran eqs. 5–12, 28, 35 by the analogy of eqs. 22–24).
OranPeriods principal(double mode_mass, double stiffness, double tether_mass) {
  OranPeriods p;
  p.beta = tether_mass / mode_mass;
  const double omega_weightless = std::sqrt(stiffness / mode_mass);  // Oran eq. 11
  p.weightless = period(omega_weightless);
  p.lumped = period(std::sqrt(stiffness / (mode_mass + tether_mass / 3)));
  p.exact = period(oran_alpha_exact(p.beta) * omega_weightless);
  return p;
}

}  // namespace

double oran_root(double beta, int n) {
  if (!(beta >= 0) || n < 1) throw std::invalid_argument("oran_root: beta must be >= 0 and n >= 1");
  const double lo0 = (n - 1) * pi;
  if (beta == 0) return lo0;
  // h(x) = x tan x − β rises monotonically from −β at (n−1)π to +∞ at (n−1)π + π/2.
  double lo = lo0, hi = lo0 + pi / 2;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid * std::tan(mid) - beta < 0) lo = mid; else hi = mid;
  }
  return 0.5 * (lo + hi);
}

double oran_alpha_exact(double beta) {
  if (beta < 1e-12) return 1.0;  // x1 = √β (1 − β/6 + ...) → α1 → 1
  return oran_root(beta, 1) / std::sqrt(beta);
}

double oran_alpha_lumped(double beta) { return 1.0 / std::sqrt(1.0 + beta / 3.0); }

OranResult oran_analysis(const OranSystem& s, int secondary_modes) {
  if (!(s.platform_mass > 0) || !(s.length > 0) || !(s.axial_stiffness > 0) || secondary_modes < 0) {
    throw std::invalid_argument("oran_analysis: platform mass, length and EA must be positive");
  }
  OranResult r;
  const double L = s.length;
  const double tether_mass = s.mass_per_length * L;                                  // Mt = mAL
  const double lateral_mass = (s.mass_per_length + s.added_mass_per_length) * L;     // (ρ + ρa) L
  r.weight_ratio = tether_mass / s.platform_mass;
  r.added_mass_ratio = s.added_mass_heave / s.platform_mass;
  // Axial (eqs. 1–12, 28): K = EA/L, M = Mp + Mav, β = Mt/(Mp + Mav).
  r.heave = principal(s.platform_mass + s.added_mass_heave, s.axial_stiffness / L, tether_mass);
  // Pitch (eq. 35 and its exact counterpart): K = EA b²/L, M = Ip + Ia, tether inertia Mt b².
  const double b2 = s.moment_arm * s.moment_arm;
  if (s.pitch_inertia > 0 && b2 > 0) {
    r.pitch = principal(s.pitch_inertia + s.added_inertia_pitch, s.axial_stiffness * b2 / L, tether_mass * b2);
  }
  // Lateral (eqs. 22–25): EA → T0, mA → ρ + ρa, Mav → Mah.
  if (s.mean_effective_tension > 0) {
    r.surge = principal(s.platform_mass + s.added_mass_surge, s.mean_effective_tension / L, lateral_mass);
  }
  const double beta_axial = r.heave.beta, beta_lateral = r.surge.beta;
  // Secondary modes: ω_n = x_n c/L with x_n the n-th root, c the wave speed along the tether.
  const double c_axial = s.mass_per_length > 0 ? std::sqrt(s.axial_stiffness / s.mass_per_length)
                                               : std::numeric_limits<double>::infinity();
  const double c_lateral = s.mean_effective_tension > 0 && s.mass_per_length + s.added_mass_per_length > 0
                               ? std::sqrt(s.mean_effective_tension / (s.mass_per_length + s.added_mass_per_length))
                               : 0.0;
  for (int n = 2; n < 2 + secondary_modes; ++n) {
    r.axial_secondary_exact.push_back(period(oran_root(beta_axial, n) * c_axial / L));
    r.axial_secondary_approx.push_back(period((n - 1) * pi * c_axial / L));  // eq. 14
    r.lateral_secondary_exact.push_back(period(oran_root(beta_lateral, n) * c_lateral / L));
    r.lateral_secondary_approx.push_back(period((n - 1) * pi * c_lateral / L));  // eq. 25
  }
  return r;
}

double oran_required_weight_ratio(double youngs_modulus, double weight_density, double length, double heave_period,
                                  double added_mass_ratio, double g) {
  // T_ph = 2π √((Mp + Mav + Mt/3) L/(EA)) with A = μt Mp g/(γ L) (eqs. 28–33).
  const double theta = youngs_modulus * g * heave_period * heave_period / (4 * pi * pi * weight_density * length * length);
  if (theta <= 1.0 / 3.0) return std::numeric_limits<double>::infinity();
  return (1 + added_mass_ratio) / (theta - 1.0 / 3.0);
}

OranSystem oran_system(const std::vector<Tether>& tethers, const std::vector<TetherState>& states, const Pose& pose,
                       const Vec3& ref, const Mat6& mass_matrix, const Mat6& added_mass, double rho, double g) {
  OranSystem s;
  s.platform_mass = mass_matrix(2, 2);
  s.added_mass_heave = added_mass(2, 2);
  s.added_mass_surge = added_mass(0, 0);
  // Pitch about the centre of gravity (read back from the mass matrix: M35 = −m x_G, M34 = m y_G,
  // M15 = m z_G about the reference point), where a TLP's pitch mode is centred more nearly than at
  // a reference point far above the tendon porches; M and A move there by M_G = Tᵀ M T.
  const double m = s.platform_mass;
  const Vec3 cog_arm = m > 0 ? Vec3(-mass_matrix(2, 4) / m, mass_matrix(2, 3) / m, mass_matrix(0, 4) / m) : Vec3::Zero();
  const Mat6 t = shift_matrix(cog_arm);
  s.pitch_inertia = (t.transpose() * mass_matrix * t)(4, 4);
  s.added_inertia_pitch = (t.transpose() * added_mass * t)(4, 4);
  if (tethers.empty()) return s;
  const Vec3 origin = ref + pose.translation + cog_arm;
  double ea_x2 = 0, length = 0;
  for (std::size_t i = 0; i < tethers.size(); ++i) {
    const Tether& t = tethers[i];
    const TetherState& st = states[i];
    const double area = pi * t.diameter * t.diameter / 4;
    const double x = st.top.x() - origin.x();
    s.axial_stiffness += t.axial_stiffness;
    ea_x2 += t.axial_stiffness * x * x;
    s.mass_per_length += t.mass_per_length;
    s.added_mass_per_length += t.added_mass_coefficient * rho * area;
    // Oran eq. 20: T0 = Te(top) + (L/2)(ρw g A_H − γ A), the effective tension at mid-length.
    s.mean_effective_tension += st.tension - 0.5 * st.length * (t.mass_per_length - rho * area) * g;
    length += st.length;
  }
  s.length = length / static_cast<double>(tethers.size());
  s.moment_arm = std::sqrt(ea_x2 / s.axial_stiffness);
  return s;
}

TetherModes tether_secondary_modes(const Tether& tether, const TetherState& state, double beta_axial,
                                   double beta_lateral, int count, double rho, double g) {
  TetherModes m;
  const double area = pi * tether.diameter * tether.diameter / 4;
  const double L = state.length;
  const double t0 = state.tension - 0.5 * L * (tether.mass_per_length - rho * area) * g;
  const double lateral_mass = tether.mass_per_length + tether.added_mass_coefficient * rho * area;
  for (int n = 2; n < 2 + count; ++n) {
    const double ca = tether.mass_per_length > 0 ? std::sqrt(tether.axial_stiffness / tether.mass_per_length)
                                                 : std::numeric_limits<double>::infinity();
    m.axial.push_back(period(oran_root(beta_axial, n) * ca / L));
    const double cl = t0 > 0 && lateral_mass > 0 ? std::sqrt(t0 / lateral_mass) : 0.0;
    m.lateral.push_back(period(oran_root(beta_lateral, n) * cl / L));
  }
  return m;
}

std::vector<TetherModeRow> tether_mode_table(const std::vector<Tether>& tethers, const std::vector<TetherState>& states,
                                             const OranResult& system, int count, double rho, double g) {
  std::vector<TetherModeRow> rows;
  for (std::size_t n = 0; n < tethers.size(); ++n) {
    const std::string name = tethers[n].name.empty() ? "tether" + std::to_string(n + 1) : tethers[n].name;
    const TetherModes m =
        tether_secondary_modes(tethers[n], states[n], system.heave.beta, system.surge.beta, count, rho, g);
    for (int k = 0; k < count; ++k) rows.push_back({name, "axial", k + 2, m.axial[k]});
    for (int k = 0; k < count; ++k) rows.push_back({name, "lateral", k + 2, m.lateral[k]});
  }
  return rows;
}

}  // namespace tethys::motion
