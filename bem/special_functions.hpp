// Special functions the free-surface Green functions need: Bessel J0, J1, Y0, Y1, K0, K1 (from the
// C++17 standard library) and the Struve functions H0, H1 (not in the standard library).
#pragma once

namespace tethys::bem {

[[nodiscard]] double bessel_j0(double x);
[[nodiscard]] double bessel_j1(double x);
[[nodiscard]] double bessel_y0(double x);  ///< x > 0
[[nodiscard]] double bessel_y1(double x);  ///< x > 0
[[nodiscard]] double bessel_k0(double x);  ///< x > 0
[[nodiscard]] double bessel_k1(double x);  ///< x > 0

/// Struve function H0(x), x >= 0: ascending series (Abramowitz & Stegun 12.1.3) for x <= 12,
/// H0 = Y0 + (2/π) ∫_0^∞ e^{-x t} (1+t²)^{-1/2} dt (A&S 12.1.29) beyond, relative error < 1e-12.
[[nodiscard]] double struve_h0(double x);
/// Struve function H1(x), x >= 0, same method (A&S 12.1.3 and 12.1.29 with ν = 1).
[[nodiscard]] double struve_h1(double x);

/// Exponential integral Ei(x), x > 0 (Cauchy principal value).
[[nodiscard]] double exponential_integral_ei(double x);

}  // namespace tethys::bem
