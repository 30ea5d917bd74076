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
#include "bem/cpu_features.hpp"
#include "bem/cubic_lagrange.hpp"
#include "bem/green_function.hpp"
#include "bem/special_functions.hpp"

#include <immintrin.h>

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
constexpr std::size_t polar_size = static_cast<std::size_t>(polar_nr) * polar_nu;

// (f, ∂f/∂X or r²∂f/∂X/X, e^{−Y}J0(X), e^{−Y}J1(X) or e^{−Y}J1(X)/X) at one node.
typedef double Node __attribute__((vector_size(32)));

struct Tables {
  // One allocation: the polar table (polar_nr × polar_nu, u fastest), then the Cartesian one
  // (cart_n × cart_n, X fastest), so that a batch picks either by an offset alone.
  std::vector<Node> nodes;
  Node* polar;
  Node* cart;
  Tables() : nodes(polar_size + static_cast<std::size_t>(cart_n) * cart_n), polar(nodes.data()), cart(nodes.data() + polar_size) {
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
  Tables(const Tables&) = delete;
  Tables& operator=(const Tables&) = delete;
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
    const Node n = interpolate(t.cart, cart_n, cart_n, X * (1 / cart_step), Y * (1 / cart_step));
    return {n[0], n[1], n[2], n[3]};
  }
  if (r >= r_exact) {
    const double inv_r = 1 / r;
    const Node n = interpolate(t.polar, polar_nu, polar_nr, Y * inv_r * (1 / u_step), (std::log(r) - rho_min) * (1 / rho_step));
    return {n[0], n[1] * X * inv_r * inv_r, n[2], n[3] * X};
  }
  const DeepWaterIntegral d = deep_water_integral(X, Y);
  return {d.f, d.f_X, std::exp(-Y) * bessel_j0(X), std::exp(-Y) * bessel_j1(X)};
}

// The batch form, in stages over a chunk of points so that everything but the 16-node stencil
// runs as SIMD loops across points (the per-point form above branches by region and calls a
// scalar log, ~55 ns a point): (1) r and ln r — ln r by glibc's vector log (libmvec, 4 ulp) in
// the AVX2 build; (2) the stencil's offset in the joint table and its weights, polar or
// Cartesian by a select; (3) the stencil, 16 four-wide multiply-adds a point; (4) the polar
// table's odd quantities back to ∂f/∂X and e^{−Y}J1; (5) the rare points outside both tables
// (r < 1e-4, r >= 24) by the per-point form. The same nodes and weights as evaluate_node: the two
// agree to the last bits of ln r.
constexpr int chunk = 64;

#pragma GCC push_options
#pragma GCC target("avx2,fma")
extern "C" __m256d _ZGVdN4v_log(__m256d);  // glibc libmvec (GLIBC_2.22)
// ln of a chunk, four at a time (the chunk's tail padded with ones).
[[gnu::noinline]] void log_chunk_avx2(const double* in, double* out) {
  for (int k = 0; k < chunk; k += 4) _mm256_store_pd(out + k, _ZGVdN4v_log(_mm256_load_pd(in + k)));
}
#pragma GCC pop_options

template <bool avx2>
[[gnu::always_inline]] inline void integral_chunk(const Tables& t, int n, const double* X, const double* Y, double* f,
                                                  double* f_X, double* ej0, double* ej1) {
  alignas(32) double r[chunk], log_r[chunk], wu[4][chunk], wv[4][chunk];
  alignas(32) double offset[chunk], stride[chunk];  // node index of the stencil's corner, row length
#pragma omp simd
  for (int k = 0; k < n; ++k) r[k] = std::sqrt(X[k] * X[k] + Y[k] * Y[k]);
  for (int k = n; k < chunk; ++k) r[k] = 1.0;  // the vector log's tail
  if constexpr (avx2) {
    log_chunk_avx2(r, log_r);
  } else {
    for (int k = 0; k < n; ++k) log_r[k] = std::log(r[k]);
  }
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    const bool polar = r[k] < r_polar;
    const double u = polar ? Y[k] / r[k] * (1 / u_step) : X[k] * (1 / cart_step);
    const double v = polar ? (log_r[k] - rho_min) * (1 / rho_step) : Y[k] * (1 / cart_step);
    // In doubles throughout (a mixed double/int select keeps GCC 12 from vectorising the loop).
    const double n_fast = polar ? polar_nu : cart_n, n_slow = polar ? polar_nr : cart_n;
    // Clamped first: a point left to stage 5 may give NaN or ±inf here (a NaN compares false and
    // takes the lower bound).
    const double u_hi = n_fast - 3.0, v_hi = n_slow - 3.0;
    const double iu = std::trunc(u < u_hi ? (u > 1.0 ? u : 1.0) : u_hi);
    const double iv = std::trunc(v < v_hi ? (v > 1.0 ? v : 1.0) : v_hi);
    const CubicWeights a = cubic_lagrange_weights(u - iu), b = cubic_lagrange_weights(v - iv);
    wu[0][k] = a.w0, wu[1][k] = a.w1, wu[2][k] = a.w2, wu[3][k] = a.w3;
    wv[0][k] = b.w0, wv[1][k] = b.w1, wv[2][k] = b.w2, wv[3][k] = b.w3;
    offset[k] = (polar ? 0.0 : static_cast<double>(polar_size)) + (iv - 1) * n_fast + (iu - 1);
    stride[k] = n_fast;
  }
  for (int k = 0; k < n; ++k) {
    const Node* p = t.nodes.data() + static_cast<std::size_t>(offset[k]);
    const std::size_t s = static_cast<std::size_t>(stride[k]);
    Node out{0, 0, 0, 0};
    for (int b = 0; b < 4; ++b) {
      const Node* row = p + b * s;
      out += wv[b][k] * (wu[0][k] * row[0] + wu[1][k] * row[1] + wu[2][k] * row[2] + wu[3][k] * row[3]);
    }
    f[k] = out[0], f_X[k] = out[1], ej0[k] = out[2], ej1[k] = out[3];
  }
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    if (r[k] < r_polar) {
      f_X[k] *= X[k] / (r[k] * r[k]);
      ej1[k] *= X[k];
    }
  }
  for (int k = 0; k < n; ++k) {
    if (r[k] >= r_exact && r[k] < r_table) continue;
    const Values v = evaluate_node(t, X[k], Y[k]);
    f[k] = v.f, f_X[k] = v.fx, ej0[k] = v.ej0, ej1[k] = v.ej1;
  }
}

template <bool avx2>
[[gnu::always_inline]] inline void integral_many_body(std::size_t count, const double* X, const double* Y, double* f,
                                                      double* f_X, double* ej0, double* ej1) {
  const Tables& t = tables();
  for (std::size_t i = 0; i < count; i += chunk) {
    const int n = static_cast<int>(std::min<std::size_t>(chunk, count - i));
    integral_chunk<avx2>(t, n, X + i, Y + i, f + i, f_X + i, ej0 + i, ej1 + i);
  }
}
[[gnu::target("avx2,fma")]] void integral_many_avx2(std::size_t count, const double* X, const double* Y, double* f,
                                                    double* f_X, double* ej0, double* ej1) {
  integral_many_body<true>(count, X, Y, f, f_X, ej0, ej1);
}
void integral_many_baseline(std::size_t count, const double* X, const double* Y, double* f, double* f_X, double* ej0,
                            double* ej1) {
  integral_many_body<false>(count, X, Y, f, f_X, ej0, ej1);
}

[[gnu::always_inline]] inline WavePart wave_part(const Tables& t, double K, double R, double z, double zeta) {
  const double X = K * R, Y = -K * (z + zeta);
  const Values n = evaluate_node(t, X, Y);
  const DeepWaterIntegral d{n.f, n.fx, -n.f - 1.0 / std::sqrt(X * X + Y * Y)};
  return deep_water_wave_part(K, d, n.ej0, n.ej1);
}

// The per-point batch, built for AVX2 + FMA (the 4-wide node vectors are one register each) and
// for baseline x86-64, chosen by the CPU's features (bem/cpu_features.hpp).
[[gnu::always_inline]] inline void wave_part_many_body(double K, std::size_t count, const double* R, const double* z,
                                                       const double* zeta, WavePart* out) {
  const Tables& t = tables();
  for (std::size_t i = 0; i < count; ++i) out[i] = wave_part(t, K, R[i], z[i], zeta[i]);
}
[[gnu::target("avx2,fma")]] void wave_part_many_avx2(double K, std::size_t count, const double* R, const double* z,
                                                    const double* zeta, WavePart* out) {
  wave_part_many_body(K, count, R, z, zeta, out);
}
void wave_part_many_baseline(double K, std::size_t count, const double* R, const double* z, const double* zeta, WavePart* out) {
  wave_part_many_body(K, count, R, z, zeta, out);
}

// The structure-of-arrays wave part (deep_water_wave_part across points, f_Y = −f − 1/r), built
// twice like the batches above.
[[gnu::always_inline]] inline void wave_part_soa_body(double K, std::size_t count, const double* R, const double* z,
                                                      const double* zeta, double* const out[8], bool avx2) {
  constexpr double two_pi = 2 * pi;
  const double K2 = K * K;
  alignas(32) double X[chunk], Y[chunk], f[chunk], fx[chunk], ej0[chunk], ej1[chunk];
  for (std::size_t i0 = 0; i0 < count; i0 += chunk) {
    const int n = static_cast<int>(std::min<std::size_t>(chunk, count - i0));
#pragma omp simd
    for (int k = 0; k < n; ++k) X[k] = K * R[i0 + k], Y[k] = -K * (z[i0 + k] + zeta[i0 + k]);
    if (avx2) integral_many_avx2(static_cast<std::size_t>(n), X, Y, f, fx, ej0, ej1);
    else integral_many_baseline(static_cast<std::size_t>(n), X, Y, f, fx, ej0, ej1);
    double *v_re = out[0] + i0, *v_im = out[1] + i0, *r_re = out[2] + i0, *r_im = out[3] + i0;
    double *z_re = out[4] + i0, *z_im = out[5] + i0, *s_re = out[6] + i0, *s_im = out[7] + i0;
#pragma omp simd
    for (int k = 0; k < n; ++k) {
      const double fy = -f[k] - 1.0 / std::sqrt(X[k] * X[k] + Y[k] * Y[k]);
      v_re[k] = 2 * K * f[k], v_im[k] = -two_pi * K * ej0[k];
      r_re[k] = 2 * K2 * fx[k], r_im[k] = two_pi * K2 * ej1[k];
      z_re[k] = s_re[k] = -2 * K2 * fy;
      z_im[k] = s_im[k] = -two_pi * K2 * ej0[k];
    }
  }
}
[[gnu::target("avx2,fma")]] void wave_part_soa_avx2(double K, std::size_t count, const double* R, const double* z,
                                                   const double* zeta, double* const out[8]) {
  wave_part_soa_body(K, count, R, z, zeta, out, true);
}
void wave_part_soa_baseline(double K, std::size_t count, const double* R, const double* z, const double* zeta,
                            double* const out[8]) {
  wave_part_soa_body(K, count, R, z, zeta, out, false);
}

class TabulatedDeepWaterGreen final : public WaveGreenFunction {
 public:
  explicit TabulatedDeepWaterGreen(double K) : K_(K) { (void)tables(); }
  WavePart evaluate(double R, double z, double zeta) const override { return wave_part(tables(), K_, R, z, zeta); }
  void evaluate_many(std::size_t count, const double* R, const double* z, const double* zeta, WavePart* out) const override {
    if (cpu_has_avx2_fma()) wave_part_many_avx2(K_, count, R, z, zeta, out);
    else wave_part_many_baseline(K_, count, R, z, zeta, out);
  }
  void evaluate_soa(std::size_t count, const double* R, const double* z, const double* zeta,
                    double* const out[8]) const override {
    if (cpu_has_avx2_fma()) wave_part_soa_avx2(K_, count, R, z, zeta, out);
    else wave_part_soa_baseline(K_, count, R, z, zeta, out);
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

void deep_water_integral_many(std::size_t count, const double* X, const double* Y, double* f, double* f_X,
                              double* decay_j0, double* decay_j1) {
  if (cpu_has_avx2_fma()) integral_many_avx2(count, X, Y, f, f_X, decay_j0, decay_j1);
  else integral_many_baseline(count, X, Y, f, f_X, decay_j0, decay_j1);
}

std::unique_ptr<WaveGreenFunction> make_deep_water_green(double K) {
  return std::make_unique<TabulatedDeepWaterGreen>(K);
}

}  // namespace tethys::bem
