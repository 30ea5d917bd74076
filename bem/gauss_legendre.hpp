// Gauss–Legendre rules on [−1, 1], for the line integrals along members (Morison strips, the
// hybrid's member axes): one implementation for every stage above bem.
#pragma once

#include <vector>

namespace tethys::bem {

/// Nodes x and weights w of the n-point rule on [−1, 1] (Newton on P_n from the Chebyshev-like
/// start cos(π(i + 3/4)/(n + 1/2)); exact for polynomials of degree 2n − 1). n >= 1.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w);

}  // namespace tethys::bem
