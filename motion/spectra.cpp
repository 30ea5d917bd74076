// Wave spectra (see spectra.hpp).
#include "motion/spectra.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tethys::motion {

double pierson_moskowitz(double omega, double hs, double tp) {
  if (!(omega > 0)) return 0;
  const double wp = 2 * std::numbers::pi / tp;
  const double r = wp / omega;
  return 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) * std::exp(-1.25 * std::pow(r, 4));
}

double jonswap(double omega, double hs, double tp, double gamma) {
  if (!(gamma >= 1)) throw std::invalid_argument("jonswap: gamma must be >= 1");
  if (!(omega > 0)) return 0;
  const double wp = 2 * std::numbers::pi / tp;
  const double sigma = omega <= wp ? 0.07 : 0.09;
  const double a = std::exp(-0.5 * std::pow((omega - wp) / (sigma * wp), 2));
  return (1 - 0.287 * std::log(gamma)) * pierson_moskowitz(omega, hs, tp) * std::pow(gamma, a);
}

WaveSpectrum make_pierson_moskowitz(double hs, double tp) {
  return [hs, tp](double omega) { return pierson_moskowitz(omega, hs, tp); };
}

WaveSpectrum make_jonswap(double hs, double tp, double gamma) {
  return [hs, tp, gamma](double omega) { return jonswap(omega, hs, tp, gamma); };
}

std::vector<double> trapezoid_weights(const std::vector<double>& omega) {
  const std::size_t n = omega.size();
  std::vector<double> w(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double h = omega[k + 1] - omega[k];
    w[k] += 0.5 * h;
    w[k + 1] += 0.5 * h;
  }
  return w;
}

double spectral_moment(const std::vector<double>& omega, const std::vector<double>& response_squared,
                       const WaveSpectrum& spectrum, int n) {
  const std::vector<double> w = trapezoid_weights(omega);
  double m = 0;
  for (std::size_t k = 0; k < omega.size(); ++k) m += w[k] * std::pow(omega[k], n) * response_squared[k] * spectrum(omega[k]);
  return m;
}

}  // namespace tethys::motion
