// Linear interpolation of the BEM coefficients in frequency and heading (see the header).
#include "motion/hydro_coefficients.hpp"

#include "mesher/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace tethys::motion {
namespace {

/// Heading difference b − a folded into [0, 360).
double ccw_gap(double a, double b) {
  double d = std::fmod(b - a, 360.0);
  return d < 0 ? d + 360.0 : d;
}

}  // namespace

HydroCoefficients::HydroCoefficients(const bem::HydroDatabase& database) : heading_deg_(database.heading_deg) {
  std::vector<std::size_t> order(database.frequencies.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return database.frequencies[a].omega < database.frequencies[b].omega;
  });
  for (std::size_t idx : order) {
    const bem::FrequencyResult& f = database.frequencies[idx];
    if (!(f.omega > 0) || !std::isfinite(f.omega)) continue;  // ω = 0 / ∞ limits are not interpolated
    if (!omega_.empty() && f.omega == omega_.back()) continue;
    if (!f.excitation_diffraction.empty() && f.excitation_diffraction.size() != heading_deg_.size()) {
      throw std::invalid_argument("HydroCoefficients: excitation vectors and headings differ in number");
    }
    omega_.push_back(f.omega);
    added_mass_.push_back(f.added_mass);
    damping_.push_back(f.radiation_damping);
    excitation_.push_back(f.excitation_diffraction.empty() ? std::vector<Vec6c>(heading_deg_.size(), Vec6c::Zero())
                                                           : f.excitation_diffraction);
  }
}

void HydroCoefficients::bracket(double omega, std::size_t& i, double& w) const {
  const auto it = std::upper_bound(omega_.begin(), omega_.end(), omega);
  if (it == omega_.begin()) {
    i = 0, w = 0;
    return;
  }
  if (it == omega_.end()) {
    i = omega_.size() - 1, w = 0;
    return;
  }
  i = static_cast<std::size_t>(it - omega_.begin()) - 1;
  w = (omega - omega_[i]) / (omega_[i + 1] - omega_[i]);
}

Mat6 HydroCoefficients::added_mass(double omega) const {
  if (omega_.empty()) return Mat6::Zero();
  std::size_t i;
  double w;
  bracket(omega, i, w);
  return w == 0 ? added_mass_[i] : Mat6((1 - w) * added_mass_[i] + w * added_mass_[i + 1]);
}

Mat6 HydroCoefficients::radiation_damping(double omega) const {
  if (omega_.empty()) return Mat6::Zero();
  std::size_t i;
  double w;
  bracket(omega, i, w);
  return w == 0 ? damping_[i] : Mat6((1 - w) * damping_[i] + w * damping_[i + 1]);
}

Vec6c HydroCoefficients::excitation_at(std::size_t f, double heading_deg) const {
  const std::vector<Vec6c>& x = excitation_[f];
  const std::size_t n = heading_deg_.size();
  for (std::size_t h = 0; h < n; ++h) {
    const double gap = ccw_gap(heading_deg_[h], heading_deg);
    if (gap < 1e-9 || 360.0 - gap < 1e-9) return x[h];
  }
  // Nearest solved heading on each side (going counter-clockwise from heading_deg).
  std::size_t below = n, above = n;
  double gap_below = 360, gap_above = 360;
  for (std::size_t h = 0; h < n; ++h) {
    const double gb = ccw_gap(heading_deg_[h], heading_deg), ga = ccw_gap(heading_deg, heading_deg_[h]);
    if (gb < gap_below) gap_below = gb, below = h;
    if (ga < gap_above) gap_above = ga, above = h;
  }
  // Interpolate only inside the solved span: the arc between two neighbours must not be the gap that
  // closes a non-covering set (the largest gap between consecutive solved headings is left out
  // unless the headings wrap around, i.e. the span is the full circle).
  std::vector<double> sorted;
  for (double h : heading_deg_) sorted.push_back(std::fmod(std::fmod(h, 360.0) + 360.0, 360.0));
  std::sort(sorted.begin(), sorted.end());
  double largest_gap = 0;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const double next = k + 1 < sorted.size() ? sorted[k + 1] : sorted[0] + 360.0;
    largest_gap = std::max(largest_gap, next - sorted[k]);
  }
  const double arc = gap_below + gap_above;
  // A set that covers the circle evenly (e.g. 0, 90, 180, 270) has all gaps ≤ 180: interpolate
  // across every gap. Otherwise refuse to cross the largest gap.
  if (n < 2 || (largest_gap > 180.0 + 1e-9 && std::abs(arc - largest_gap) < 1e-9)) {
    throw InputError("heading " + std::to_string(heading_deg) + " deg is outside the solved headings");
  }
  const double w = gap_below / arc;
  return (1 - w) * x[below] + w * x[above];
}

Vec6c HydroCoefficients::excitation(double omega, double heading_deg) const {
  if (omega_.empty()) return Vec6c::Zero();
  std::size_t i;
  double w;
  bracket(omega, i, w);
  if (w == 0) return excitation_at(i, heading_deg);
  return (1 - w) * excitation_at(i, heading_deg) + w * excitation_at(i + 1, heading_deg);
}

}  // namespace tethys::motion
