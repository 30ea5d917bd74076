// Finite-depth wave part of the free-surface Green function (John 1950; WAMIT Theory Manual 2.12).
//
// G = 1/r + 1/r'' + 2 PV∫_0^∞ (k+K) e^{−kh} cosh k(z+h) cosh k(ζ+h) / (k sinh kh − K cosh kh) J0(kR) dk
//     − iπ c0 J0(k0 R),
// c0 the residue of the integrand at the propagating root k0 (k0 tanh k0h = K). Writing the
// integrand with a = e^{−2kh}, v = z + ζ and T(k) = e^{k(z−ζ−2h)} + e^{−k(z−ζ+2h)} + e^{−k(v+4h)}:
//   P(k) = (k+K) [e^{kv} + T] / Dn,   Dn = (k − K) − (k + K) a.
// Its deep-water part (k+K) e^{kv}/(k−K) integrates to 1/r' + 2K f(KR, −Kv) (bem/green_deep.cpp);
// the rest E = P − (k+K)e^{kv}/(k−K) = (k+K)[T/Dn + e^{k(v−2h)}(k+K)/(Dn (k−K))] decays like e^{−kh}.
// Its poles at k0 (residue c0) and at K (residue −2K e^{Kv}) are removed by subtracting
// c e^{(k−p)w}/(k−p), whose principal-value integrals are again the deep-water f:
//   PV∫ e^{(k−p)w} J0(kR)/(k−p) dk = e^{−pw} f(pR, −pw).
// The regular remainder is integrated by composite Gauss–Legendre. For R >= h/2 the eigenfunction
// expansion (John 1950; Newman 1985 eq. 30) converges fast and is used instead:
//   G = −π c0 [Y0(k0R) + i J0(k0R)] + 4 Σ_n (μn²+K²)/(h(μn²+K²) − K) cos μn(z+h) cos μn(ζ+h) K0(μn R),
// μn tan μn h = −K.
#include "bem/green_function.hpp"
#include "bem/special_functions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace tethys::bem {
namespace {

constexpr double pi = std::numbers::pi;

// 6-point Gauss–Legendre on [-1, 1] (Abramowitz & Stegun table 25.4).
constexpr std::array<double, 3> gl6_x{0.2386191860831969, 0.6612093864662645, 0.9324695142031521};
constexpr std::array<double, 3> gl6_w{0.4679139345726910, 0.3607615730481386, 0.1713244923791704};

struct Residue {
  double c, dz, dzeta;
};

class FiniteDepthGreen final : public WaveGreenFunction {
 public:
  FiniteDepthGreen(double K, double h) : K_(K), h_(h), k0_(wavenumber_from_deep(K, h)) {
    // Evanescent roots μn h in ((n − 1/2)π, nπ) of μ tan μh = −K, by safeguarded Newton on
    // y = nπ − μh ∈ (0, π/2): (nπ − y) tan y = K h.
    const double Kh = K_ * h_;
    for (int n = 1; n <= max_modes; ++n) {
      double lo = 0.0, hi = 0.5 * pi;
      double y = std::min(0.5 * pi * 0.999, Kh / (n * pi));
      for (int it = 0; it < 100; ++it) {
        const double fy = (n * pi - y) * std::tan(y) - Kh;
        if (fy > 0) hi = y; else lo = y;
        const double dfy = -std::tan(y) + (n * pi - y) / (std::cos(y) * std::cos(y));
        double next = y - fy / dfy;
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - y) < 1e-15 * (1.0 + y)) { y = next; break; }
        y = next;
      }
      mu_[n - 1] = (n * pi - y) / h_;
    }
    // Subtraction weight e^{(k−p)w}: decays like the remainder (e^{−kh}) but keeps e^{−pw} modest.
    w_ = -std::min(h_, 20.0 / std::max(k0_, K_));
  }

  WavePart evaluate(double R, double z, double zeta) const override {
    return R >= series_radius * h_ ? by_series(R, z, zeta) : by_integral(R, z, zeta);
  }
  bool has_seabed_image() const override { return true; }
  double wavenumber() const override { return k0_; }

  static constexpr int max_modes = 64;
  static constexpr double series_radius = 0.5;

 private:
  // Residue of P at k0 with its z and ζ derivatives.
  Residue residue_k0(double z, double zeta) const {
    const double k = k0_, v = z + zeta, h = h_;
    const double e1 = std::exp(k * (z - zeta - 2 * h)), e2 = std::exp(-k * (z - zeta + 2 * h));
    const double e3 = std::exp(-k * (v + 4 * h)), ev = std::exp(k * v);
    const double a = std::exp(-2 * k * h);
    const double dDn = 1 - a + 2 * h * (k + K_) * a;
    const double s = (k + K_) / dDn;
    return {s * (ev + e1 + e2 + e3), s * k * (ev + e1 - e2 - e3), s * k * (ev - e1 + e2 - e3)};
  }

  WavePart by_series(double R, double z, double zeta) const {
    const Residue c = residue_k0(z, zeta);
    const double x = k0_ * R;
    const double y0 = bessel_y0(x), j0 = bessel_j0(x), y1 = bessel_y1(x), j1 = bessel_j1(x);
    std::complex<double> g = -pi * c.c * std::complex<double>(y0, j0);
    std::complex<double> gR = pi * c.c * k0_ * std::complex<double>(y1, j1);
    std::complex<double> gz = -pi * c.dz * std::complex<double>(y0, j0);
    std::complex<double> gzeta = -pi * c.dzeta * std::complex<double>(y0, j0);
    double sg = 0, sR = 0, sz = 0, szeta = 0;
    for (int n = 0; n < max_modes; ++n) {
      const double mu = mu_[n];
      const double arg = mu * R;
      if (arg > 36.0) break;  // K0(36) ≈ 4e−17
      const double cn = 4.0 * (mu * mu + K_ * K_) / (h_ * (mu * mu + K_ * K_) - K_);
      const double cz = std::cos(mu * (z + h_)), czeta = std::cos(mu * (zeta + h_));
      const double k0v = bessel_k0(arg), k1v = bessel_k1(arg);
      sg += cn * cz * czeta * k0v;
      sR -= cn * cz * czeta * mu * k1v;
      sz -= cn * mu * std::sin(mu * (z + h_)) * czeta * k0v;
      szeta -= cn * mu * cz * std::sin(mu * (zeta + h_)) * k0v;
    }
    g += sg; gR += sR; gz += sz; gzeta += szeta;
    // Remove the Rankine terms the panels integrate exactly.
    const double d1 = z - zeta, d2 = z + zeta, d3 = z + zeta + 2 * h_;
    const double r1 = std::hypot(R, d1), r2 = std::hypot(R, d2), r3 = std::hypot(R, d3);
    const double i1 = 1 / r1, i2 = 1 / r2, i3 = 1 / r3;
    WavePart w;
    w.value = g - (i1 + i2 + i3);
    w.d_dR = gR + R * (i1 * i1 * i1 + i2 * i2 * i2 + i3 * i3 * i3);
    w.d_dz = gz + d1 * i1 * i1 * i1 + d2 * i2 * i2 * i2 + d3 * i3 * i3 * i3;
    w.d_dzeta = gzeta - d1 * i1 * i1 * i1 + d2 * i2 * i2 * i2 + d3 * i3 * i3 * i3;
    return w;
  }

  WavePart by_integral(double R, double z, double zeta) const {
    const double h = h_, K = K_, k0 = k0_, w = w_, v = z + zeta;
    const Residue c0 = residue_k0(z, zeta);
    // Residue of E at K (from the subtracted deep-water integrand), with derivatives.
    const double eKv = std::exp(K * v);
    const Residue cK{-2 * K * eKv, -2 * K * K * eKv, -2 * K * K * eKv};

    // Slowest decay rate of the remainder and the subtractions.
    const double decay = std::min({2 * h - (z - zeta), z - zeta + 2 * h, v + 4 * h, 2 * h - v, -w});
    const double kmax = 32.0 / decay;      // e^{−32} ≈ 1e−14 of the integrand's scale
    const double width = std::min(1.0 / h, 2.0 / std::max(R, 1e-300));  // poles ±iπ/(2h); J0 oscillation
    const int panels = std::max(1, static_cast<int>(std::ceil(kmax / width)));
    const double dk = kmax / panels;

    double sv = 0, sR = 0, sz = 0, szeta = 0;
    for (int p = 0; p < panels; ++p) {
      const double mid = (p + 0.5) * dk;
      for (int side = -1; side <= 1; side += 2) {
        for (std::size_t q = 0; q < gl6_x.size(); ++q) {
          const double k = mid + side * 0.5 * dk * gl6_x[q];
          const double weight = 0.5 * dk * gl6_w[q];
          const double a = std::exp(-2 * k * h);
          const double Dn = (k - K) - (k + K) * a;
          const double e1 = std::exp(k * (z - zeta - 2 * h)), e2 = std::exp(-k * (z - zeta + 2 * h));
          const double e3 = std::exp(-k * (v + 4 * h)), e4 = std::exp(k * (v - 2 * h));
          const double T = e1 + e2 + e3, Tz = k * (e1 - e2 - e3), Tzeta = k * (-e1 + e2 - e3);
          const double q4 = (k + K) / (Dn * (k - K));
          const double kp = k + K;
          const double E = kp * (T / Dn + e4 * q4);
          const double Ez = kp * (Tz / Dn + k * e4 * q4);
          const double Ezeta = kp * (Tzeta / Dn + k * e4 * q4);
          const double s0 = std::exp((k - k0) * w) / (k - k0);
          const double sK = std::exp((k - K) * w) / (k - K);
          const double reg = E - c0.c * s0 - cK.c * sK;
          const double regz = Ez - c0.dz * s0 - cK.dz * sK;
          const double regzeta = Ezeta - c0.dzeta * s0 - cK.dzeta * sK;
          const double j0 = bessel_j0(k * R), j1 = bessel_j1(k * R);
          sv += weight * reg * j0;
          sR -= weight * reg * k * j1;
          sz += weight * regz * j0;
          szeta += weight * regzeta * j0;
        }
      }
    }
    // Principal-value integrals of the subtractions, and the deep-water part at K.
    const DeepWaterIntegral f0 = deep_water_integral_fast(k0 * R, -k0 * w);
    const DeepWaterIntegral fK = deep_water_integral_fast(K * R, -K * w);
    const DeepWaterIntegral fd = deep_water_integral_fast(K * R, -K * v);
    const double a0 = std::exp(-k0 * w), aK = std::exp(-K * w);
    sv += c0.c * a0 * f0.f + cK.c * aK * fK.f + 2 * K * fd.f;
    sR += c0.c * a0 * k0 * f0.f_X + cK.c * aK * K * fK.f_X + 2 * K * K * fd.f_X;
    sz += c0.dz * a0 * f0.f + cK.dz * aK * fK.f - 2 * K * K * fd.f_Y;
    szeta += c0.dzeta * a0 * f0.f + cK.dzeta * aK * fK.f - 2 * K * K * fd.f_Y;
    const double j0 = bessel_j0(k0 * R), j1 = bessel_j1(k0 * R);
    WavePart out;
    out.value = {sv, -pi * c0.c * j0};
    out.d_dR = {sR, pi * c0.c * k0 * j1};
    out.d_dz = {sz, -pi * c0.dz * j0};
    out.d_dzeta = {szeta, -pi * c0.dzeta * j0};
    return out;
  }

  double K_, h_, k0_, w_{0};
  std::array<double, max_modes> mu_{};
};

}  // namespace

double wavenumber_from_deep(double K, double h) {
  if (!(K > 0)) throw std::invalid_argument("wavenumber_from_deep: K must be positive");
  if (!(h < std::numeric_limits<double>::infinity())) return K;
  // Safeguarded Newton on F(x) = x tanh x − K h for x = k h, bracketed by [lo, hi].
  const double Kh = K * h;
  double lo = 0.0, hi = std::max(Kh, std::sqrt(Kh)) + 1.0;
  while (hi * std::tanh(hi) < Kh) hi *= 2;
  double x = std::max(Kh, std::sqrt(Kh));
  x = std::min(x, hi);
  for (int it = 0; it < 200; ++it) {
    const double t = std::tanh(x);
    const double fx = x * t - Kh;
    if (fx > 0) hi = x; else lo = x;
    double next = x - fx / (t + x * (1 - t * t));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-16 * x) { x = next; break; }
    x = next;
  }
  return x / h;
}

std::unique_ptr<WaveGreenFunction> make_finite_depth_green_exact(double K, double h) {
  return std::make_unique<FiniteDepthGreen>(K, h);
}

}  // namespace tethys::bem
