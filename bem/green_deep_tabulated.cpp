// Fast deep-water wave part: the exact integral of green_deep.cpp tabulated once per process and
// interpolated, with the far-field expansion beyond the table (Newman 1985 takes the same three
// regions with polynomial fits; tabulation plays the role of Delhommeau's tables in Capytaine).
//
// Regions in (X, Y) = (K R, −K(z+ζ)), r = √(X² + Y²):
//   r < 1e-4          exact evaluation (rare: coincident points at very low frequency);
//   1e-4 <= r < 2     polar table in (ln r, u = Y/r): the log singularity at r = 0 becomes linear in
//                     ln r, so cubic interpolation stays accurate. f is even in X (J0(uX)), hence a
//                     smooth function of X² = r²(1 − u²) and of u; the odd quantities are tabulated
//                     as r² ∂f/∂X / X and e^{−Y}J1(X)/X, smooth in u up to the axis u = 1. (The
//                     angle atan2(Y, X) served before: u costs a division instead of ~40 ns.)
//   2 <= r < 24       Cartesian table, spacing 0.04;
//   r >= 24           f = −π e^{−Y} Y0(X) − Σ_n n! P_n(Y/r)/r^{n+1} (Newman 1985 eq. 16; the
//                     non-oscillating series from expanding 1/(u−1) about u = 0), n <= 16.
// Each node holds four values (one 4-wide vector, so a 4×4 cubic Lagrange stencil is 16 vector
// multiply-adds); ∂f/∂Y = −f − 1/r exactly. Accuracy against the exact evaluation is checked in
// tests/green_function_test.cpp (DeepWaterTable*).
#include "bem/green_function.hpp"
#include "bem/special_functions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace tethys::bem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double r_exact = 1e-4, r_polar = 2.0, r_table = 24.0;
constexpr double cart_step = 0.04;
constexpr int cart_n = static_cast<int>(r_table / cart_step) + 4;  // nodes per axis, with a margin
constexpr double rho_min = -9.3, rho_max = 0.75;                    // ln r range of the polar table
constexpr int polar_nr = 503, polar_nu = 129;
constexpr double rho_step = (rho_max - rho_min) / (polar_nr - 1);
constexpr double u_step = 1.0 / (polar_nu - 1);

// (f, ∂f/∂X or r²∂f/∂X/X, e^{−Y}J0(X), e^{−Y}J1(X) or e^{−Y}J1(X)/X) at one node.
typedef double Node __attribute__((vector_size(32)));

// Cubic Lagrange weights for the 4 nodes at offsets −1, 0, 1, 2 around t ∈ [0, 1).
[[gnu::always_inline]] inline void cubic_weights(double t, double w[4]) {
  const double tm1 = t - 1, tm2 = t - 2, tp1 = t + 1;
  w[0] = -t * tm1 * tm2 / 6;
  w[1] = tp1 * tm1 * tm2 / 2;
  w[2] = -tp1 * t * tm2 / 2;
  w[3] = tp1 * t * tm1 / 6;
}

struct Tables {
  std::vector<Node> cart;   // cart_n × cart_n, X fastest
  std::vector<Node> polar;  // polar_nr × polar_nu, u fastest
  Tables() : cart(static_cast<std::size_t>(cart_n) * cart_n), polar(static_cast<std::size_t>(polar_nr) * polar_nu) {
#pragma omp parallel for schedule(dynamic, 4)
    for (int iy = 0; iy < cart_n; ++iy) {
      for (int ix = 0; ix < cart_n; ++ix) {
        const double X = ix * cart_step, Y = iy * cart_step;
        Node& n = cart[static_cast<std::size_t>(iy) * cart_n + ix];
        if (std::hypot(X, Y) < 1.0) {  // never used by a stencil (the polar table covers r < 2)
          n = Node{0, 0, 0, 0};
          continue;
        }
        const DeepWaterIntegral d = deep_water_integral(X, Y);
        n = Node{d.f, d.f_X, std::exp(-Y) * bessel_j0(X), std::exp(-Y) * bessel_j1(X)};
      }
    }
#pragma omp parallel for schedule(dynamic, 4)
    for (int ir = 0; ir < polar_nr; ++ir) {
      const double r = std::exp(rho_min + ir * rho_step);
      for (int iu = 0; iu < polar_nu; ++iu) {
        const double u = std::min(1.0, iu * u_step);
        const double X = r * std::sqrt(std::max(0.0, 1 - u * u)), Y = r * u;
        const DeepWaterIntegral d = deep_water_integral(X, Y);
        const double decay = std::exp(-Y);
        Node& n = polar[static_cast<std::size_t>(ir) * polar_nu + iu];
        if (X > 0) {
          n = Node{d.f, r * r * d.f_X / X, decay * bessel_j0(X), decay * bessel_j1(X) / X};
        } else {
          // On the axis: f is axisymmetric harmonic, so ∂f/∂X / X → f_XX = −f_YY/2, and
          // f_YY = f + 1/Y + 1/Y² there (from f_Y = −f − 1/r); J1(X)/X → 1/2.
          n = Node{d.f, -0.5 * (Y * Y * d.f + Y + 1), decay * bessel_j0(0.0), 0.5 * decay};
        }
      }
    }
  }
};

const Tables& tables() {
  static const Tables t;  // built once, thread-safe (C++11 static initialisation)
  return t;
}

// Interpolates a table at fractional index (u, v) with u along the fast axis.
[[gnu::always_inline]] inline Node interpolate(const Node* table, int n_fast, int n_slow, double u, double v) {
  int iu = static_cast<int>(u), iv = static_cast<int>(v);
  iu = std::clamp(iu, 1, n_fast - 3);
  iv = std::clamp(iv, 1, n_slow - 3);
  double wu[4], wv[4];
  cubic_weights(u - iu, wu);
  cubic_weights(v - iv, wv);
  Node out{0, 0, 0, 0};
  for (int b = 0; b < 4; ++b) {
    const Node* row = table + static_cast<std::size_t>(iv - 1 + b) * n_fast + (iu - 1);
    const Node line = wu[0] * row[0] + wu[1] * row[1] + wu[2] * row[2] + wu[3] * row[3];
    out += wv[b] * line;
  }
  return out;
}

struct Values {
  double f, fx, ej0, ej1;
};

// Far field: Legendre recurrences for P_n(u) and P'_{n+1}(u) give f and ∂f/∂X of the series.
Values far_field(double X, double Y, double r) {
  const double u = Y / r, inv = 1.0 / r;
  double p_prev = 1.0, p = u;           // P_0, P_1
  double dp_prev = 0.0, dp = 1.0;       // P_0', P_1'
  double fact = 1.0, rp = inv;          // n!, 1/r^{n+1}
  double series = p_prev * rp;          // n = 0
  double series_x = -X * dp * rp * inv * inv;  // −X P_1'(u)/r^3
  for (int n = 1; n <= 16; ++n) {
    fact *= n;
    rp *= inv;
    const double term = fact * p * rp;
    // P_{n+1} and P'_{n+1} by the three-term recurrence.
    const double p_next = ((2 * n + 1) * u * p - n * p_prev) / (n + 1);
    const double dp_next = dp_prev + (2 * n + 1) * p;
    series += term;
    series_x += -fact * X * dp_next * rp * inv * inv;
    p_prev = p, p = p_next;
    dp_prev = dp, dp = dp_next;
    if (std::abs(term) < 1e-17 * std::abs(series)) break;
  }
  Values out{-series, -series_x, 0, 0};
  // The oscillating part −π e^{−Y} Y0(X) belongs to the expansion for large X only; near the axis
  // (X < 8, hence Y > 22.6 here) the true e^{−Y} part is bounded and below 1e−9 relative.
  if (X >= 8.0 && Y < 36.0) {
    const double decay = std::exp(-Y);
    out.f += -pi * decay * bessel_y0(X);
    out.fx += pi * decay * bessel_y1(X);
    out.ej0 = decay * bessel_j0(X);
    out.ej1 = decay * bessel_j1(X);
  }
  return out;
}

// f, ∂f/∂X, e^{−Y}J0, e^{−Y}J1 at (X, Y) by region.
[[gnu::always_inline]] inline Values evaluate_node(const Tables& t, double X, double Y) {
  const double r2 = X * X + Y * Y, r = std::sqrt(r2);
  if (r >= r_table) return far_field(X, Y, r);
  if (r >= r_polar) {
    const Node n = interpolate(t.cart.data(), cart_n, cart_n, X * (1 / cart_step), Y * (1 / cart_step));
    return {n[0], n[1], n[2], n[3]};
  }
  if (r >= r_exact) {
    const double inv_r = 1 / r;
    const Node n = interpolate(t.polar.data(), polar_nu, polar_nr, Y * inv_r * (1 / u_step), (std::log(r) - rho_min) * (1 / rho_step));
    return {n[0], n[1] * X * inv_r * inv_r, n[2], n[3] * X};
  }
  const DeepWaterIntegral d = deep_water_integral(X, Y);
  return {d.f, d.f_X, std::exp(-Y) * bessel_j0(X), std::exp(-Y) * bessel_j1(X)};
}

[[gnu::always_inline]] inline WavePart wave_part(const Tables& t, double K, double R, double z, double zeta) {
  const double X = K * R, Y = -K * (z + zeta);
  const Values n = evaluate_node(t, X, Y);
  const DeepWaterIntegral d{n.f, n.fx, -n.f - 1.0 / std::sqrt(X * X + Y * Y)};
  return deep_water_wave_part(K, d, n.ej0, n.ej1);
}

// The batch loop, compiled twice (AVX2 and baseline x86-64) and chosen at load time: the 4-wide
// node vectors are one AVX register each.
[[gnu::target_clones("arch=haswell", "default")]]
void wave_part_many(double K, std::size_t count, const double* R, const double* z, const double* zeta, WavePart* out) {
  const Tables& t = tables();
  for (std::size_t i = 0; i < count; ++i) out[i] = wave_part(t, K, R[i], z[i], zeta[i]);
}

class TabulatedDeepWaterGreen final : public WaveGreenFunction {
 public:
  explicit TabulatedDeepWaterGreen(double K) : K_(K) { (void)tables(); }
  WavePart evaluate(double R, double z, double zeta) const override { return wave_part(tables(), K_, R, z, zeta); }
  void evaluate_many(std::size_t count, const double* R, const double* z, const double* zeta, WavePart* out) const override {
    wave_part_many(K_, count, R, z, zeta, out);
  }
  bool has_seabed_image() const override { return false; }
  bool deep_water() const override { return true; }
  double wavenumber() const override { return K_; }

 private:
  double K_;
};

}  // namespace

DeepWaterIntegral deep_water_integral_fast(double X, double Y) {
  const Values n = evaluate_node(tables(), X, Y);
  return {n.f, n.fx, -n.f - 1.0 / std::sqrt(X * X + Y * Y)};
}

std::unique_ptr<WaveGreenFunction> make_deep_water_green(double K) {
  return std::make_unique<TabulatedDeepWaterGreen>(K);
}

}  // namespace tethys::bem
