// Frequency and heading brackets (see the header).
#include "motion/interpolation.hpp"

#include "mesher/errors.hpp"

#include <algorithm>
#include <cmath>

namespace tethys::motion {
namespace {

/// Heading difference b − a folded into [0, 360).
double ccw_gap(double a, double b) {
  double d = std::fmod(b - a, 360.0);
  return d < 0 ? d + 360.0 : d;
}

}  // namespace

Bracket frequency_bracket(const std::vector<double>& omega, double value) {
  const auto it = std::upper_bound(omega.begin(), omega.end(), value);
  if (it == omega.begin()) return {0, 0, 0.0};
  if (it == omega.end()) return {omega.size() - 1, omega.size() - 1, 0.0};
  const std::size_t i = static_cast<std::size_t>(it - omega.begin()) - 1;
  return {i, i + 1, (value - omega[i]) / (omega[i + 1] - omega[i])};
}

Bracket heading_bracket(const std::vector<double>& heading_deg, double value_deg, const std::string& what) {
  const std::size_t n = heading_deg.size();
  for (std::size_t h = 0; h < n; ++h) {
    const double gap = ccw_gap(heading_deg[h], value_deg);
    if (gap < 1e-9 || 360.0 - gap < 1e-9) return {h, h, 0.0};
  }
  // Nearest solved heading on each side (going counter-clockwise from value_deg).
  std::size_t below = n, above = n;
  double gap_below = 360, gap_above = 360;
  for (std::size_t h = 0; h < n; ++h) {
    const double gb = ccw_gap(heading_deg[h], value_deg), ga = ccw_gap(value_deg, heading_deg[h]);
    if (gb < gap_below) gap_below = gb, below = h;
    if (ga < gap_above) gap_above = ga, above = h;
  }
  // Interpolate only inside the solved span: the arc between two neighbours must not be the gap
  // that closes a non-covering set (the largest gap between consecutive solved headings is left out
  // unless the headings wrap around, i.e. the span is the full circle). A set that covers the
  // circle evenly (e.g. 0, 90, 180, 270) has all gaps ≤ 180: interpolate across every gap.
  std::vector<double> sorted;
  for (double h : heading_deg) sorted.push_back(std::fmod(std::fmod(h, 360.0) + 360.0, 360.0));
  std::sort(sorted.begin(), sorted.end());
  double largest_gap = 0;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const double next = k + 1 < sorted.size() ? sorted[k + 1] : sorted[0] + 360.0;
    largest_gap = std::max(largest_gap, next - sorted[k]);
  }
  const double arc = gap_below + gap_above;
  if (n < 2 || (largest_gap > 180.0 + 1e-9 && std::abs(arc - largest_gap) < 1e-9)) {
    throw InputError(what + "heading " + std::to_string(value_deg) + " deg is outside the solved headings");
  }
  return {below, above, gap_below / arc};
}

}  // namespace tethys::motion
