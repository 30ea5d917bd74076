// Where a frequency and a heading fall among the solved ones: the two neighbours and the linear
// weight, shared by every table interpolated from the BEM (A, B, X, drift, field-point elevation).
// docs/motion_theory.md §5.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tethys::motion {

/// value = (1 − weight) v[lower] + weight v[upper].
struct Bracket {
  std::size_t lower{0}, upper{0};
  double weight{0};
};

/// Linear in ω between the sorted, distinct `omega` [rad/s]; below the first or above the last the
/// nearest one (weight 0: no extrapolation). `omega` must not be empty.
[[nodiscard]] Bracket frequency_bracket(const std::vector<double>& omega, double value);

/// Linear in heading between the nearest solved headings on either side (counter-clockwise), over
/// the full circle when the solved headings cover it (no gap wider than 180°), else only inside
/// their span. A solved heading (to 1e-9°) matches itself with weight 0. Throws InputError
/// "<what>heading X deg is outside the solved headings" otherwise (a single heading only matches itself).
[[nodiscard]] Bracket heading_bracket(const std::vector<double>& heading_deg, double value_deg, const std::string& what = "");

}  // namespace tethys::motion
