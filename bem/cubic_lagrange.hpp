// Cubic (4-point) Lagrange interpolation weights, shared by the tabulated Green functions.
#pragma once

namespace tethys::bem {

/// Weights of the nodes at offsets −1, 0, 1, 2 for the point t ∈ [0, 1) between nodes 0 and 1
/// (t outside extrapolates). Named members, not an array: a loop that calls this stays
/// vectorisable (GCC 12 keeps a loop over small local arrays scalar).
struct CubicWeights {
  double w0, w1, w2, w3;
};

[[nodiscard, gnu::always_inline]] inline CubicWeights cubic_lagrange_weights(double t) {
  const double tm1 = t - 1, tm2 = t - 2, tp1 = t + 1;
  return {-t * tm1 * tm2 / 6, tp1 * tm1 * tm2 / 2, -tp1 * t * tm2 / 2, tp1 * t * tm1 / 6};
}

/// The same into w[0..3].
[[gnu::always_inline]] inline void cubic_weights(double t, double w[4]) {
  const CubicWeights c = cubic_lagrange_weights(t);
  w[0] = c.w0, w[1] = c.w1, w[2] = c.w2, w[3] = c.w3;
}

}  // namespace tethys::bem
