// Bessel and Struve functions for the Green functions. Struve H0/H1 follow Abramowitz & Stegun
// ch. 12: the ascending series where it is well conditioned, and the Laplace-type integral for
// H_ν − Y_ν, integrated by Gauss–Laguerre quadrature, for large arguments.
#include "bem/special_functions.hpp"

#include <Eigen/Dense>

#include <array>
#include <math.h>

#include <cmath>
#include <numbers>

namespace tethys::bem {
namespace {

constexpr double pi = std::numbers::pi;

// Gauss–Laguerre rule (weight e^{-u} on [0, ∞)) by Golub–Welsch, built once. 48 nodes integrate
// (1 + (u/x)²)^{±1/2} for x >= 12 to better than 1e-13 relative (checked in the tests).
struct GaussLaguerre {
  static constexpr int n = 48;
  std::array<double, n> node{}, weight{};
  GaussLaguerre() {
    Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      jacobi(i, i) = 2.0 * i + 1.0;
      if (i + 1 < n) jacobi(i, i + 1) = jacobi(i + 1, i) = i + 1.0;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(jacobi);
    for (int i = 0; i < n; ++i) {
      node[i] = eig.eigenvalues()(i);
      const double v0 = eig.eigenvectors()(0, i);
      weight[i] = v0 * v0;
    }
  }
};

const GaussLaguerre& laguerre() {
  static const GaussLaguerre rule;
  return rule;
}

constexpr double series_limit = 12.0;

}  // namespace

// glibc's j0/j1/y0/y1 (POSIX) agree with std::cyl_bessel_j/cyl_neumann to 3e-15 and are about
// 13 times faster here (30 ns against 400 ns per call).
double bessel_j0(double x) { return ::j0(x); }
double bessel_j1(double x) { return ::j1(x); }
double bessel_y0(double x) { return ::y0(x); }
double bessel_y1(double x) { return ::y1(x); }
double bessel_k0(double x) { return std::cyl_bessel_k(0.0, x); }
double bessel_k1(double x) { return std::cyl_bessel_k(1.0, x); }

double struve_h0(double x) {
  if (x <= series_limit) {
    // A&S 12.1.3: H0 = (2/π) Σ (-1)^k (x/2)^{2k+1} / Γ(k+3/2)².
    const double q = 0.25 * x * x;
    double term = 2.0 * x / pi;  // k = 0 term including the 2/π factor
    double sum = term;
    for (int k = 0; k < 200; ++k) {
      term *= -q / ((k + 1.5) * (k + 1.5));
      sum += term;
      if (std::abs(term) < 1e-17 * std::abs(sum)) break;
    }
    return sum;
  }
  // A&S 12.1.29: H0 − Y0 = (2/π) ∫_0^∞ e^{-xt} (1+t²)^{-1/2} dt = (2/(π x)) ∫ e^{-u} (1+(u/x)²)^{-1/2} du.
  const GaussLaguerre& g = laguerre();
  double s = 0.0;
  for (int i = 0; i < GaussLaguerre::n; ++i) {
    const double t = g.node[i] / x;
    s += g.weight[i] / std::sqrt(1.0 + t * t);
  }
  return bessel_y0(x) + 2.0 / (pi * x) * s;
}

double struve_h1(double x) {
  if (x <= series_limit) {
    // A&S 12.1.3: H1 = (2/π) Σ (-1)^k (x/2)^{2k+2} / (Γ(k+3/2) Γ(k+5/2)).
    const double q = 0.25 * x * x;
    double term = 2.0 * x * x / (3.0 * pi);
    double sum = term;
    for (int k = 0; k < 200; ++k) {
      term *= -q / ((k + 1.5) * (k + 2.5));
      sum += term;
      if (std::abs(term) < 1e-17 * std::abs(sum)) break;
    }
    return sum;
  }
  // A&S 12.1.29 with ν = 1: H1 − Y1 = (2x/π) ∫_0^∞ e^{-xt} (1+t²)^{1/2} dt.
  const GaussLaguerre& g = laguerre();
  double s = 0.0;
  for (int i = 0; i < GaussLaguerre::n; ++i) {
    const double t = g.node[i] / x;
    s += g.weight[i] * std::sqrt(1.0 + t * t);
  }
  return bessel_y1(x) + 2.0 / pi * s;
}

double exponential_integral_ei(double x) { return std::expint(x); }

}  // namespace tethys::bem
