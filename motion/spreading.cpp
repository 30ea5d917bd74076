// cos^2s directional spreading (see spreading.hpp).
#include "motion/spreading.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tethys::motion {

double cos2s_spreading(double delta_rad, double s) {
  constexpr double pi = std::numbers::pi;
  if (std::abs(delta_rad) >= pi / 2) return 0;
  // K = Γ(s+1)/(√π Γ(s+½)) through lgamma: Γ overflows for the large s of narrow spreading.
  const double k = std::exp(std::lgamma(s + 1) - std::lgamma(s + 0.5)) / std::sqrt(pi);
  return k * std::pow(std::cos(delta_rad), 2 * s);
}

std::vector<SpreadHeading> spread_headings(double mean_heading_deg, double s, int count) {
  if (count < 1) throw std::invalid_argument("spread_headings: count must be >= 1");
  if (!(s >= 0)) throw std::invalid_argument("spread_headings: the spreading exponent s must be >= 0");
  if (count == 1 || std::isinf(s)) return {{mean_heading_deg, 1.0}};
  constexpr double pi = std::numbers::pi;
  const double bin = pi / count;
  std::vector<SpreadHeading> out;
  double sum = 0;
  for (int k = 0; k < count; ++k) {
    const double a = -pi / 2 + k * bin;
    const int n = 64;  // Simpson intervals per bin: D is smooth inside ±90°
    double integral = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      integral += w * cos2s_spreading(a + bin * i / n, s);
    }
    integral *= bin / n / 3;
    out.push_back({mean_heading_deg + (a + 0.5 * bin) * 180 / pi, integral});
    sum += integral;
  }
  for (SpreadHeading& h : out) h.weight /= sum;
  return out;
}

}  // namespace tethys::motion
