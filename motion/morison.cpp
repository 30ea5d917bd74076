// Morison strips, wave kinematics and drag linearisation (see morison.hpp, docs/motion_theory.md §6).
#include "motion/morison.hpp"

#include "bem/gauss_legendre.hpp"

#include "bem/green_function.hpp"
#include "bem/incident_wave.hpp"
#include "mesher/errors.hpp"

#include <Eigen/Eigenvalues>

#include <array>
#include <cmath>
#include <numbers>

namespace tethys::motion {
namespace {

constexpr double pi = std::numbers::pi;

using bem::gauss_legendre;

/// Fixed rule for the Gaussian integrals: composite Gauss–Legendre, 8 points per panel.
struct Rule {
  std::vector<double> x, w;
  Rule() { gauss_legendre(8, x, w); }
};
const Rule& rule8() {
  static const Rule r;
  return r;
}

/// ∇(|u| u) = |u| I + u uᵀ/|u| (0 at u = 0).
Eigen::Matrix2d drag_gradient(const Eigen::Vector2d& u) {
  const double s = u.norm();
  if (s == 0) return Eigen::Matrix2d::Zero();
  return s * Eigen::Matrix2d::Identity() + u * u.transpose() / s;
}

/// ∫ g(z) φ(z) dz over [a, b] with φ the standard normal density, composite Gauss–Legendre.
template <typename F>
void normal_integral(double a, double b, int panels, F&& accumulate) {
  const Rule& r = rule8();
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h;
    for (std::size_t q = 0; q < r.x.size(); ++q) {
      const double z = c + 0.5 * h * r.x[q];
      accumulate(z, 0.5 * h * r.w[q] * std::exp(-0.5 * z * z) / std::sqrt(2 * pi));
    }
  }
}

}  // namespace

double wavenumber(double omega, const bem::Environment& env) {
  return bem::wavenumber_from_deep(omega * omega / env.g, env.depth);
}

Vec3c wave_velocity(const Vec3& x, double omega, double heading_deg, const bem::Environment& env) {
  const bem::IncidentWave wave(omega, wavenumber(omega, env), env.depth, env.g, heading_deg * pi / 180);
  Vec3 p = x;
  if (p.z() > 0) p.z() = 0;
  return wave.velocity(p);
}

std::vector<MorisonStrip> morison_strips(const std::vector<MorisonElement>& elements, const Pose& pose,
                                         const Vec3& ref, double rho) {
  std::vector<MorisonStrip> strips;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    const MorisonElement& m = elements[e];
    const std::string who = "Morison element '" + m.name + "'";
    if (!(m.diameter > 0)) throw InputError(who + ": diameter must be positive");
    if (!(m.drag_coefficient >= 0) || !(m.added_mass_coefficient >= 0)) throw InputError(who + ": negative Cd or Ca");
    if (m.strips < 1) throw InputError(who + ": strips must be at least 1");
    Vec3 a = pose.position(m.end_a, ref), b = pose.position(m.end_b, ref);
    const double full = (b - a).norm();
    if (!(full > 0)) throw InputError(who + ": ends coincide");
    const Vec3 axis = (b - a) / full;
    // Keep the submerged part (z ≤ 0) at this pose.
    if (a.z() > 0 && b.z() > 0) continue;
    if (a.z() > 0) a = a + (b - a) * (a.z() / (a.z() - b.z()));
    if (b.z() > 0) b = b + (a - b) * (b.z() / (b.z() - a.z()));
    const double len = (b - a).norm();
    if (!(len > 0)) continue;
    const Vec3 helper = std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 n1 = helper.cross(axis).normalized().cross(axis).normalized();
    const Vec3 n2 = axis.cross(n1);
    std::vector<double> x, w;
    gauss_legendre(m.strips, x, w);
    const double area = pi * m.diameter * m.diameter / 4;
    for (int q = 0; q < m.strips; ++q) {
      MorisonStrip s;
      s.element = static_cast<int>(e);
      s.point = a + (b - a) * (0.5 * (1 + x[q]));
      s.axis = axis;
      s.normal_basis.col(0) = n1;
      s.normal_basis.col(1) = n2;
      s.length = 0.5 * len * w[q];
      s.drag_factor = 0.5 * rho * m.drag_coefficient * m.diameter * s.length;
      if (m.inertia) {
        s.added_mass = rho * m.added_mass_coefficient * area * s.length;
        s.inertia_mass = rho * (1 + m.added_mass_coefficient) * area * s.length;
      }
      strips.push_back(s);
    }
  }
  return strips;
}

DragLinearisation linearise_drag_regular(const Eigen::Vector2d& current, const Eigen::Vector2cd& amplitude) {
  DragLinearisation d;
  const Eigen::Vector2d ar = amplitude.real(), ai = amplitude.imag();
  // Averages over one cycle by the trapezoidal rule, spectrally accurate for periodic integrands
  // (|u|u has a jump in its second derivative at u = 0: error O(N⁻³), < 1e-8 at N = 720).
  constexpr int n = 720;
  Eigen::Matrix2d cuu = Eigen::Matrix2d::Zero(), cfu = Eigen::Matrix2d::Zero();
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, n> f, du, u;
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * pi * k / n;
    du[k] = ar * std::cos(phi) - ai * std::sin(phi);  // Re{â e^{iφ}}
    u[k] = current + du[k];
    f[k] = u[k].norm() * u[k];
    mean += f[k] / n;
    cuu += du[k] * du[k].transpose() / n;
  }
  for (int k = 0; k < n; ++k) cfu += (f[k] - mean) * du[k].transpose() / n;
  d.mean = mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cuu);
  const Eigen::Vector2d lambda = eig.eigenvalues();  // ascending
  const Eigen::Matrix2d v = eig.eigenvectors();
  const double top = lambda(1);
  if (!(top > 0)) {
    d.gain = drag_gradient(current);  // no oscillation: the tangent at the current
    return d;
  }
  // Least squares on each principal axis e_j of the orbit: G e_j = cov(f, ũ·e_j) / λ_j. Across a
  // (nearly) straight orbit, λ_0 → 0, that quotient loses its digits (rounding in cov / λ_0: at
  // λ_0 = 1e-12 λ_1 it was 1e-4 noisy, enough to stall the RAO iteration of a column in oblique
  // waves). Its limit is the gradient weighted by 2 sin²φ' = 2 (1 − (ũ·e_1)²/(2λ_1)), with φ' the
  // orbit's phase (expand f about the straight orbit: the even part drops, cov → λ_0·2⟨sin²φ' ∇f⟩),
  // continuous with the quotient; it is used below 1e-6 λ_1, where its error is O(√(λ_0/λ_1)).
  d.gain.setZero();
  const Eigen::Vector2d major = v.col(1);
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector2d e = v.col(j);
    if (j == 1 || lambda(j) > 1e-6 * top) {
      d.gain += (cfu * e / lambda(j)) * e.transpose();
    } else {
      Eigen::Matrix2d weighted = Eigen::Matrix2d::Zero();
      for (int k = 0; k < n; ++k) {
        const double along = du[k].dot(major);
        weighted += 2 * std::max(0.0, 1 - along * along / (2 * top)) * drag_gradient(u[k]) / n;
      }
      d.gain += weighted * e * e.transpose();
    }
  }
  return d;
}

DragLinearisation linearise_drag_stochastic(const Eigen::Vector2d& current, const Eigen::Matrix2d& covariance) {
  DragLinearisation d;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (covariance + covariance.transpose()));
  const Eigen::Vector2d lambda = eig.eigenvalues().cwiseMax(0.0);
  const Eigen::Matrix2d v = eig.eigenvectors();
  const double top = lambda(1);
  if (!(top > 0)) {
    d.gain = drag_gradient(current);
    d.mean = current.norm() * current;
    return d;
  }
  constexpr double zmax = 8.5;  // e^{−zmax²/2} ≈ 2e-16
  if (lambda(0) <= 1e-12 * top) {
    // One-dimensional oscillation u = U + σ z e: integrate over z, splitting at the zero of u when the
    // current has no component across e (there |u| has its kink).
    const Eigen::Vector2d e = v.col(1);
    const double sigma = std::sqrt(top);
    const Eigen::Vector2d across = current - current.dot(e) * e;
    const double kink = -current.dot(e) / sigma;
    auto add = [&](double z, double weight) {
      const Eigen::Vector2d u = current + sigma * z * e;
      d.gain += weight * drag_gradient(u);
      d.mean += weight * u.norm() * u;
    };
    if (across.norm() <= 1e-12 * (current.norm() + sigma) && std::abs(kink) < zmax) {
      normal_integral(-zmax, kink, 64, add);
      normal_integral(kink, zmax, 64, add);
    } else {
      normal_integral(-zmax, zmax, 128, add);
    }
    return d;
  }
  // Two-dimensional: u = U + L z, L = V Λ^{1/2}, z standard normal in polar coordinates (z = ρ e_α):
  // E[g] = (1/2π) ∫_0^{2π} ∫_0^∞ g ρ e^{−ρ²/2} dρ dα (trapezoidal in α, Gauss–Legendre in ρ).
  const Eigen::Matrix2d l = v * lambda.cwiseSqrt().asDiagonal();
  const Rule& r = rule8();
  constexpr int n_alpha = 96, panels = 24;
  const double h = zmax / panels;
  for (int k = 0; k < n_alpha; ++k) {
    const double alpha = 2 * pi * (k + 0.5) / n_alpha;
    const Eigen::Vector2d dir = l * Eigen::Vector2d(std::cos(alpha), std::sin(alpha));
    for (int p = 0; p < panels; ++p) {
      for (std::size_t q = 0; q < r.x.size(); ++q) {
        const double rho = (p + 0.5 + 0.5 * r.x[q]) * h;
        const double weight = 0.5 * h * r.w[q] * rho * std::exp(-0.5 * rho * rho) / n_alpha;
        const Eigen::Vector2d u = current + rho * dir;
        d.gain += weight * drag_gradient(u);
        d.mean += weight * u.norm() * u;
      }
    }
  }
  return d;
}

double drag_gain_stochastic_1d(double current, double sigma) {
  if (!(sigma > 0)) return 2 * std::abs(current);
  const double x = current / (std::sqrt(2.0) * sigma);
  // E[2|u|], u ~ N(U, σ²): 2[σ √(2/π) e^{−U²/2σ²} + U erf(U/√2σ)] (Krolikowski & Gay 1980).
  return 2 * (sigma * std::sqrt(2 / pi) * std::exp(-x * x) + current * std::erf(x));
}

double drag_mean_stochastic_1d(double current, double sigma) {
  if (!(sigma > 0)) return std::abs(current) * current;
  const double x = current / (std::sqrt(2.0) * sigma);
  // E[|u| u] = (U² + σ²) erf(U/√2σ) + √(2/π) U σ e^{−U²/2σ²}.
  return (current * current + sigma * sigma) * std::erf(x) + std::sqrt(2 / pi) * current * sigma * std::exp(-x * x);
}

Vec6 current_drag_force(const std::vector<MorisonStrip>& strips, const CurrentProfile& current, const Vec3& origin) {
  Vec6 q = Vec6::Zero();
  if (current.points.empty()) return q;
  for (const MorisonStrip& s : strips) {
    const Vec3 u = current.velocity(s.point.z());
    const Vec3 un = u - u.dot(s.axis) * s.axis;
    q += generalised_force(s.drag_factor * un.norm() * un, s.point - origin);
  }
  return q;
}

Vec3 CurrentProfile::velocity(double z) const {
  if (points.empty()) return Vec3::Zero();
  // Piecewise linear in z over the table sorted by z; constant beyond its ends.
  const Point* lo = nullptr;
  const Point* hi = nullptr;
  for (const Point& p : points) {
    if (p.z <= z && (!lo || p.z > lo->z)) lo = &p;
    if (p.z >= z && (!hi || p.z < hi->z)) hi = &p;
  }
  auto vec = [](const Point& p) {
    const double a = p.direction_deg * pi / 180;
    return Vec3(p.speed * std::cos(a), p.speed * std::sin(a), 0);
  };
  if (!lo) return vec(*hi);
  if (!hi) return vec(*lo);
  if (hi->z == lo->z) return vec(*lo);
  const double w = (z - lo->z) / (hi->z - lo->z);
  return (1 - w) * vec(*lo) + w * vec(*hi);
}

}  // namespace tethys::motion
