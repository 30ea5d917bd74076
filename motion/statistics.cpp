// Response statistics (see statistics.hpp).
#include "motion/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tethys::motion {

double rayleigh_mpm(double sigma, double cycles) {
  if (!(cycles > std::exp(0.5))) return sigma;
  return sigma * std::sqrt(2 * std::log(cycles));
}

double exponential_mpm(double sigma, double cycles) {
  if (!(cycles > std::exp(1.0))) return 0.0;
  return sigma * (std::log(cycles) - 1);
}

SpectralStatistics spectral_statistics(const std::vector<double>& omega, const std::vector<double>& s, double duration) {
  if (omega.size() != s.size()) throw std::invalid_argument("spectral_statistics: omega and spectrum sizes differ");
  const std::vector<double> w = trapezoid_weights(omega);
  SpectralStatistics r;
  for (std::size_t k = 0; k < omega.size(); ++k) {
    r.m0 += w[k] * s[k];
    r.m1 += w[k] * omega[k] * s[k];
    r.m2 += w[k] * omega[k] * omega[k] * s[k];
  }
  r.sigma = std::sqrt(std::max(r.m0, 0.0));
  if (r.m0 > 0 && r.m2 > 0) {
    r.tz = 2 * std::numbers::pi * std::sqrt(r.m0 / r.m2);
    r.cycles = duration / r.tz;
    r.mpm = rayleigh_mpm(r.sigma, r.cycles);
    r.bandwidth = std::sqrt(std::max(0.0, 1 - r.m1 * r.m1 / (r.m0 * r.m2)));
  }
  return r;
}

std::vector<double> response_spectrum(const ResponseTable& table, const std::vector<double>& heading_weight,
                                      const std::vector<std::complex<double>>& c, const WaveSpectrum& spectrum) {
  if (heading_weight.size() != table.heading_deg.size() || table.value.size() != table.heading_deg.size()) {
    throw std::invalid_argument("response_spectrum: one weight per heading of the table is needed");
  }
  if (c.size() != table.response.size()) throw std::invalid_argument("response_spectrum: one coefficient per response is needed");
  std::vector<double> out(table.omega.size(), 0.0);
  for (std::size_t h = 0; h < table.heading_deg.size(); ++h) {
    if (heading_weight[h] == 0) continue;
    for (std::size_t k = 0; k < table.omega.size(); ++k) {
      std::complex<double> sum = 0;
      for (std::size_t r = 0; r < c.size(); ++r) {
        if (c[r] != 0.0) sum += c[r] * table.value[h][k][r];
      }
      out[k] += heading_weight[h] * std::norm(sum);
    }
  }
  for (std::size_t k = 0; k < table.omega.size(); ++k) out[k] *= spectrum(table.omega[k]);
  return out;
}

std::vector<double> response_spectrum(const ResponseTable& table, const std::vector<double>& heading_weight,
                                      std::size_t response, const WaveSpectrum& spectrum) {
  if (response >= table.response.size()) throw std::invalid_argument("response_spectrum: no such response");
  std::vector<std::complex<double>> c(table.response.size(), 0.0);
  c[response] = 1.0;
  return response_spectrum(table, heading_weight, c, spectrum);
}

double low_frequency_mpm(const SpectralStatistics& r, double quasi_static_bandwidth, double* weight) {
  double w = quasi_static_bandwidth > 0 ? std::clamp(r.bandwidth / quasi_static_bandwidth, 0.0, 1.0) : 0.0;
  if (weight) *weight = w;
  return (1 - w) * rayleigh_mpm(r.sigma, r.cycles) + w * exponential_mpm(r.sigma, r.cycles);
}

double combined_extreme(double wf_mpm, double wf_sigma, double lf_mpm, double lf_sigma) {
  return std::max(lf_mpm + 2 * wf_sigma, wf_mpm + 2 * lf_sigma);
}

}  // namespace tethys::motion
