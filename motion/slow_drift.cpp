// Slow drift (see slow_drift.hpp).
#include "motion/slow_drift.hpp"

#include "bem/wave_drift_damping.hpp"
#include "mesher/errors.hpp"
#include "motion/interpolation.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>

namespace tethys::motion {
namespace {

/// The drift set of one frequency, in the brief's order of preference, and its name.
const std::vector<Vec6>* pick_set(const bem::FrequencyResult& f, std::string& name) {
  if (!f.drift_momentum.floating.empty()) return name = "momentum (floating)", &f.drift_momentum.floating;
  if (!f.drift_momentum.fixed.empty()) return name = "momentum (fixed)", &f.drift_momentum.fixed;
  if (!f.drift_pressure.floating.empty()) return name = "pressure (floating)", &f.drift_pressure.floating;
  if (!f.drift_pressure.fixed.empty()) return name = "pressure (fixed)", &f.drift_pressure.fixed;
  return nullptr;
}

}  // namespace

DriftCoefficients::DriftCoefficients(const bem::HydroDatabase& db) : heading_deg_(db.heading_deg) {
  std::map<double, std::vector<Vec6>> by_omega;
  std::vector<std::string> names;
  for (const bem::FrequencyResult& f : db.frequencies) {
    std::string name;
    const std::vector<Vec6>* set = pick_set(f, name);
    if (!set || set->size() != heading_deg_.size()) continue;
    by_omega[f.omega] = *set;
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  for (auto& [w, v] : by_omega) {
    omega_.push_back(w);
    value_.push_back(v);
  }
  for (const std::string& n : names) source_ += (source_.empty() ? "" : " + ") + n;
  if (source_.empty()) source_ = "none";
}

Vec6 DriftCoefficients::at_frequency(std::size_t f, double heading_deg) const {
  const std::vector<Vec6>& x = value_[f];
  const Bracket b = heading_bracket(heading_deg_, heading_deg, "drift coefficients: ");
  return b.weight == 0 ? x[b.lower] : Vec6((1 - b.weight) * x[b.lower] + b.weight * x[b.upper]);
}

Vec6 DriftCoefficients::at(double omega, double heading_deg) const {
  if (omega_.empty() || !(omega > 0)) return Vec6::Zero();
  if (omega <= omega_.front()) return omega / omega_.front() * at_frequency(0, heading_deg);
  if (omega >= omega_.back()) return at_frequency(omega_.size() - 1, heading_deg);
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(omega_.begin(), omega_.end(), omega) - omega_.begin()) - 1;
  const double w = (omega - omega_[i]) / (omega_[i + 1] - omega_[i]);
  return (1 - w) * at_frequency(i, heading_deg) + w * at_frequency(i + 1, heading_deg);
}

Vec6 DriftCoefficients::derivative(double omega, double heading_deg) const {
  if (omega_.empty() || !(omega > 0) || omega >= omega_.back()) return Vec6::Zero();
  if (omega <= omega_.front()) return at_frequency(0, heading_deg) / omega_.front();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(omega_.begin(), omega_.end(), omega) - omega_.begin()) - 1;
  return (at_frequency(i + 1, heading_deg) - at_frequency(i, heading_deg)) / (omega_[i + 1] - omega_[i]);
}

Vec6 mean_drift_coefficient(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings, double omega) {
  Vec6 d = Vec6::Zero();
  if (drift.empty()) return d;
  for (const SpreadHeading& h : headings) d += h.weight * drift.at(omega, h.heading_deg);
  return d;
}

Vec6 mean_drift_load(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings,
                     const WaveSpectrum& spectrum, const std::vector<double>& omega) {
  const std::vector<double> w = trapezoid_weights(omega);
  Vec6 f = Vec6::Zero();
  if (drift.empty()) return f;
  // Σ a² D over the components, a² = 2 S dω (the mean of the second-order force, Newman 1974).
  for (std::size_t k = 0; k < omega.size(); ++k) f += 2 * w[k] * spectrum(omega[k]) * mean_drift_coefficient(drift, headings, omega[k]);
  return f;
}

Mat6 newman_force_spectrum(const DriftFunction& drift, const WaveSpectrum& spectrum, double omega_min, double omega_max,
                           double mu, int points) {
  Mat6 s = Mat6::Zero();
  const double upper = omega_max - mu;
  if (!(upper > omega_min) || points < 2) return s;
  const double h = (upper - omega_min) / (points - 1);
  for (int i = 0; i < points; ++i) {
    const double w = omega_min + i * h;
    const double weight = (i == 0 || i == points - 1) ? 0.5 * h : h;
    const double ss = spectrum(w) * spectrum(w + mu);
    if (ss == 0) continue;
    const Vec6 d = drift(w + 0.5 * mu);  // Newman (1974): T(ω_i, ω_j) ≈ T at the mean frequency
    s += 8 * weight * ss * d * d.transpose();
  }
  return s;
}

Mat6 newman_force_spectrum(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings,
                           const WaveSpectrum& spectrum, double omega_min, double omega_max, double mu, int points) {
  if (drift.empty()) return Mat6::Zero();
  return newman_force_spectrum([&](double w) { return mean_drift_coefficient(drift, headings, w); }, spectrum, omega_min,
                               omega_max, mu, points);
}

/// ∂D/∂β [per rad] at (ω, β): central difference of the heading interpolant (the average slope of
/// the two segments at a solved heading), one-sided at the edge of the solved span, zero with one heading.
Vec6 heading_derivative(const DriftCoefficients& drift, double omega, double heading_deg) {
  constexpr double step = 0.5;  // [deg], well inside any gap between solved headings
  const double per_rad = 180 / std::numbers::pi;
  auto value = [&](double deg) -> std::optional<Vec6> {
    try {
      return drift.at(omega, deg);
    } catch (const InputError&) {
      return std::nullopt;
    }
  };
  const std::optional<Vec6> plus = value(heading_deg + step), minus = value(heading_deg - step);
  if (plus && minus) return (*plus - *minus) / (2 * step) * per_rad;
  const Vec6 centre = drift.at(omega, heading_deg);
  if (plus) return (*plus - centre) / step * per_rad;
  if (minus) return (centre - *minus) / step * per_rad;
  return Vec6::Zero();
}

Mat6 wave_drift_damping(const DriftCoefficients& drift, const std::vector<SpreadHeading>& headings,
                        const WaveSpectrum& spectrum, const std::vector<double>& omega, double g) {
  Mat6 b = Mat6::Zero();
  if (drift.empty()) return b;
  const std::vector<double> w = trapezoid_weights(omega);
  constexpr int loads[3] = {0, 1, 5};  // surge and sway forces, yaw moment
  for (const SpreadHeading& h : headings) {
    const double beta = h.heading_deg * std::numbers::pi / 180;
    for (std::size_t k = 0; k < omega.size(); ++k) {
      const double wk = omega[k];
      const double s = spectrum(wk);
      if (s == 0) continue;
      const Vec6 d = drift.at(wk, h.heading_deg), dw = drift.derivative(wk, h.heading_deg);
      const Vec6 db = heading_derivative(drift, wk, h.heading_deg);
      for (const int i : loads) {
        // Aranha's formula (bem/wave_drift_damping.hpp) on the interpolant's derivatives.
        const Eigen::Vector2d per_amplitude = bem::aranha_damping_row(wk, beta, d(i), dw(i), db(i), g);
        for (int j = 0; j < 2; ++j) b(i, j) += h.weight * 2 * w[k] * s * per_amplitude(j);
      }
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (b(i, i) < 0) {
      b(i, i) = 0;
      b(i, 1 - i) = 0;
    }
  }
  return b;
}

std::array<bool, 6> unrestrained_dofs(const LowFrequencySystem& system) {
  std::array<bool, 6> free{};
  for (int d = 0; d < 6; ++d) free[static_cast<std::size_t>(d)] = !(system.stiffness(d, d) > 0);
  return free;
}

double excursion_switch_frequency(double duration) { return 2 * std::numbers::pi * (8 + 0.25) / duration; }

double excursion_variance(const std::vector<double>& mu, const std::vector<double>& spectrum, double duration) {
  if (mu.empty() || mu.size() != spectrum.size() || !(duration > 0)) return 0;
  const double mu0 = excursion_switch_frequency(duration);
  auto integrand = [&](double m, double s) { return m < mu0 ? s * 2 * (1 - std::cos(m * duration)) : 2 * s; };
  // The velocity spectrum μ² S_x is smooth at μ = 0: the integrand there is its value × T².
  double previous_mu = 0, previous = mu.front() * mu.front() * spectrum.front() * duration * duration;
  double sum = 0, at_switch = 0;
  for (std::size_t k = 0; k < mu.size(); ++k) {
    const double value = integrand(mu[k], spectrum[k]);
    if (previous_mu < mu0 && mu[k] >= mu0) {
      const double w = (mu0 - previous_mu) / (mu[k] - previous_mu);
      at_switch = (k == 0 ? spectrum[k] : (1 - w) * spectrum[k - 1] + w * spectrum[k]);
    }
    sum += 0.5 * (mu[k] - previous_mu) * (previous + value);
    previous_mu = mu[k], previous = value;
  }
  return sum + 2 * at_switch / duration;
}

std::vector<double> low_frequency_grid(const LowFrequencySystem& system, double mu_max, int uniform, double duration) {
  std::vector<double> mu;
  for (int k = 1; k <= uniform; ++k) mu.push_back(mu_max * k / uniform);
  const std::array<bool, 6> free = unrestrained_dofs(system);
  if (duration > 0 && std::find(free.begin(), free.end(), true) != free.end()) {
    // Resolve cos μT up to μ0 (8¼ periods, 24 points each), then the 1/μ² fall-off geometrically.
    const double mu0 = excursion_switch_frequency(duration);
    const int fine = 24 * 8 + 6;  // μ0 T = 2π (8 + 1/4): 198 steps of 2π/(24 T)
    for (int k = 1; k <= fine; ++k) mu.push_back(mu0 * k / fine);
    for (int k = 1; k <= 200; ++k) mu.push_back(mu0 * std::pow(50.0, k / 200.0));
    mu.erase(std::remove_if(mu.begin(), mu.end(), [&](double x) { return x > mu_max; }), mu.end());
  }
  // Undamped natural frequencies of (M, C): eigenvalues of M⁻¹ C (C is not symmetric: general solver).
  Eigen::EigenSolver<Mat6> solver(system.mass.inverse() * system.stiffness, false);
  for (int m = 0; m < 6; ++m) {
    const std::complex<double> lambda = solver.eigenvalues()(m);
    if (!(lambda.real() > 0)) continue;
    const double wn = std::sqrt(lambda.real());
    if (!(wn < mu_max)) continue;
    for (int k = 0; k <= 120; ++k) {
      const double offset = std::pow(10.0, -4.0 + 3.7 * k / 120.0);
      for (double sign : {-1.0, 1.0}) {
        const double x = wn * (1 + sign * offset);
        if (x > 0 && x <= mu_max) mu.push_back(x);
      }
    }
    mu.push_back(wn);
  }
  std::sort(mu.begin(), mu.end());
  mu.erase(std::unique(mu.begin(), mu.end(), [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }),
           mu.end());
  return mu;
}

LowFrequencyResponse low_frequency_response(const LowFrequencySystem& system,
                                            const std::vector<Eigen::Matrix<double, 1, 6>>& combinations,
                                            const std::vector<double>& mu, const LoadSpectrum& drift_load,
                                            const LoadSpectrum& wind_load) {
  LowFrequencyResponse out;
  out.mu = mu;
  const std::size_t nc = combinations.size();
  out.drift.assign(nc, std::vector<double>(mu.size(), 0.0));
  out.wind = out.drift;
  out.total = out.drift;
  out.quasi_static = out.drift;
  const Eigen::FullPivLU<Mat6> static_lu(system.stiffness);
  const bool has_stiffness = static_lu.isInvertible();
  const Mat6 c_inv = has_stiffness ? Mat6(static_lu.inverse()) : Mat6::Zero();
  for (std::size_t k = 0; k < mu.size(); ++k) {
    const double m = mu[k];
    const Mat6c z = (system.stiffness - m * m * system.mass).cast<std::complex<double>>() +
                    std::complex<double>(0, m) * system.damping.cast<std::complex<double>>();
    const Mat6c h = z.fullPivLu().inverse();
    const Mat6 sd = drift_load(m), sw = wind_load(m);
    for (std::size_t c = 0; c < nc; ++c) {
      const Eigen::Matrix<std::complex<double>, 1, 6> ch = combinations[c].cast<std::complex<double>>() * h;
      out.drift[c][k] = (ch * sd.cast<std::complex<double>>() * ch.adjoint())(0, 0).real();
      out.wind[c][k] = (ch * sw.cast<std::complex<double>>() * ch.adjoint())(0, 0).real();
      out.total[c][k] = out.drift[c][k] + out.wind[c][k];
      const Eigen::Matrix<double, 1, 6> cq = combinations[c] * c_inv;
      out.quasi_static[c][k] = (cq * (sd + sw) * cq.transpose())(0, 0);
    }
  }
  return out;
}

}  // namespace tethys::motion
