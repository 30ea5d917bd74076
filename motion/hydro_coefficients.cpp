// Linear interpolation of the BEM coefficients in frequency and heading (see the header).
#include "motion/hydro_coefficients.hpp"

#include "mesher/errors.hpp"
#include "motion/interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace tethys::motion {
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
  const Bracket b = frequency_bracket(omega_, omega);
  i = b.lower, w = b.weight;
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
  const Bracket b = heading_bracket(heading_deg_, heading_deg);
  return b.weight == 0 ? x[b.lower] : Vec6c((1 - b.weight) * x[b.lower] + b.weight * x[b.upper]);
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
