// Aranha's wave-drift damping from the drift coefficients (see the header).
#include "bem/wave_drift_damping.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <numbers>
#include <stdexcept>

namespace tethys::bem {
namespace {

// Derivative at x[i] of the values y over the sorted abscissae x: the derivative of the parabola
// through three neighbouring points (centred inside, one-sided at the ends: second order, exact
// for quadratics), the chord with only two points.
double derivative(const std::vector<double>& x, const std::vector<double>& y, std::size_t i) {
  const std::size_t n = x.size();
  if (n < 2) return 0;
  if (n == 2) return (y[1] - y[0]) / (x[1] - x[0]);
  const std::size_t a = i == 0 ? 0 : (i == n - 1 ? n - 3 : i - 1);
  const double x0 = x[a], x1 = x[a + 1], x2 = x[a + 2], t = x[i];
  // d/dt of the Lagrange basis polynomials at t.
  const double l0 = ((t - x1) + (t - x2)) / ((x0 - x1) * (x0 - x2));
  const double l1 = ((t - x0) + (t - x2)) / ((x1 - x0) * (x1 - x2));
  const double l2 = ((t - x0) + (t - x1)) / ((x2 - x0) * (x2 - x1));
  return l0 * y[a] + l1 * y[a + 1] + l2 * y[a + 2];
}

}  // namespace

Eigen::Vector2d aranha_damping_row(double omega, double heading_rad, double drift, double d_domega, double d_dheading,
                                   double g) {
  // Aranha (1994): F̄(U) = (1 − 4τ cos β) F̄(ω − kU cos β, β + 2τ sin β), τ = Uω/g, for a velocity
  // U along x; B = −∂F̄/∂U at U = 0 (Clark, Malenica & Molin 1993), and likewise along y.
  const double c = std::cos(heading_rad), s = std::sin(heading_rad), scale = omega / g;
  const double radial = 4 * drift + omega * d_domega;
  return {scale * (radial * c - 2 * s * d_dheading), scale * (radial * s + 2 * c * d_dheading)};
}

std::vector<std::vector<DriftDampingMatrix>> wave_drift_damping(const std::vector<double>& omega,
                                                                 const std::vector<double>& heading_deg,
                                                                 const std::vector<std::vector<Vec6>>& drift, double g) {
  const std::size_t nf = omega.size(), nh = heading_deg.size();
  if (nf < 2) throw std::invalid_argument("wave-drift damping needs at least two frequencies");
  if (drift.size() != nf) throw std::invalid_argument("wave-drift damping: one drift row per frequency expected");
  for (const auto& row : drift) {
    if (row.size() != nh) throw std::invalid_argument("wave-drift damping: one drift value per heading expected");
  }
  const double pi = std::numbers::pi;
  std::vector<std::size_t> by_omega(nf);
  std::iota(by_omega.begin(), by_omega.end(), 0);
  std::sort(by_omega.begin(), by_omega.end(), [&](std::size_t a, std::size_t b) { return omega[a] < omega[b]; });
  std::vector<double> w_sorted(nf);
  for (std::size_t f = 0; f < nf; ++f) w_sorted[f] = omega[by_omega[f]];
  for (std::size_t f = 1; f < nf; ++f) {
    if (!(w_sorted[f] > w_sorted[f - 1])) throw std::invalid_argument("wave-drift damping: repeated frequency");
  }
  std::vector<std::size_t> by_heading(nh);
  std::iota(by_heading.begin(), by_heading.end(), 0);
  std::sort(by_heading.begin(), by_heading.end(), [&](std::size_t a, std::size_t b) { return heading_deg[a] < heading_deg[b]; });
  std::vector<double> beta(nh);
  for (std::size_t b = 0; b < nh; ++b) beta[b] = heading_deg[by_heading[b]] * pi / 180;
  // Evenly spaced round the full circle: periodic central differences.
  bool periodic = nh >= 3;
  for (std::size_t b = 0; periodic && b < nh; ++b) {
    const double step = 2 * pi / static_cast<double>(nh);
    periodic = std::abs(beta[b] - beta[0] - step * static_cast<double>(b)) < 1e-9;
  }
  const int components[3] = {0, 1, 5};
  std::vector<std::vector<DriftDampingMatrix>> out(nf, std::vector<DriftDampingMatrix>(nh, DriftDampingMatrix::Zero()));
  for (int c = 0; c < 3; ++c) {
    const int i = components[c];
    for (std::size_t b = 0; b < nh; ++b) {
      std::vector<double> y(nf);
      for (std::size_t f = 0; f < nf; ++f) y[f] = drift[by_omega[f]][b](i);
      for (std::size_t f = 0; f < nf; ++f) {
        const double w = w_sorted[f], F = y[f], dF_dw = derivative(w_sorted, y, f);
        // ∂F/∂β at this frequency over the sorted headings.
        std::vector<double> yb(nh);
        for (std::size_t h = 0; h < nh; ++h) yb[h] = drift[by_omega[f]][by_heading[h]](i);
        const std::size_t hb = static_cast<std::size_t>(std::find(by_heading.begin(), by_heading.end(), b) - by_heading.begin());
        double dF_db = 0;
        if (periodic) {
          const double step = 2 * pi / static_cast<double>(nh);
          dF_db = (yb[(hb + 1) % nh] - yb[(hb + nh - 1) % nh]) / (2 * step);
        } else if (nh >= 2) {
          dF_db = derivative(beta, yb, hb);
        }
        out[by_omega[f]][b].row(c) = aranha_damping_row(w, beta[hb], F, dF_dw, dF_db, g).transpose();
      }
    }
  }
  return out;
}

}  // namespace tethys::bem
