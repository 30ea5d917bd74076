// Wind profile, gust spectra and wind loads (see wind.hpp).
#include "motion/wind.hpp"

#include "motion/rigid_body.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tethys::motion {
namespace {

constexpr double pi = std::numbers::pi;

Vec3 wind_unit(double direction_deg) {
  const double b = direction_deg * pi / 180;
  return Vec3(std::cos(b), std::sin(b), 0);
}

/// Generalised force of a unit force along `e` at arm r: (e, r × e).
Vec6 generalised(const Vec3& e, const Vec3& r) {
  Vec6 q;
  q << e, r.cross(e);
  return q;
}

double height(double z) { return std::max(z, 1.0); }

}  // namespace

double mean_wind_speed(const WindProfile& p, double z) {
  if (!(p.reference_speed >= 0)) throw std::invalid_argument("wind: the reference speed must be >= 0");
  if (!(p.reference_height > 0)) throw std::invalid_argument("wind: the reference height must be > 0");
  const double h = height(z);
  switch (p.kind) {
    case WindProfileKind::power:
      return p.reference_speed * std::pow(h / p.reference_height, p.power_exponent);
    case WindProfileKind::logarithmic:
      if (!(p.roughness_length > 0) || !(p.roughness_length < p.reference_height)) {
        throw std::invalid_argument("wind: the roughness length must be > 0 and below the reference height");
      }
      return p.reference_speed * std::log(h / p.roughness_length) / std::log(p.reference_height / p.roughness_length);
    case WindProfileKind::npd: {
      // ISO 19901-1 (2005) eq. A.7-1: U0 is the one-hour mean at 10 m.
      const double u0 = p.reference_speed;
      const double c = 0.0573 * std::sqrt(1 + 0.15 * u0);
      return u0 * (1 + c * std::log(h / 10));
    }
  }
  return p.reference_speed;
}

double api_turbulence_intensity(double z) {
  const double h = height(z), zs = 20.0;
  return h <= zs ? 0.15 * std::pow(h / zs, -0.125) : 0.15 * std::pow(h / zs, -0.275);
}

double gust_spectrum_hz(const GustSpectrum& gust, const WindProfile& profile, double f, double z) {
  if (!(f > 0)) return 0;
  const double h = height(z);
  switch (gust.kind) {
    case GustSpectrumKind::none: return 0;
    case GustSpectrumKind::api: {
      const double u = mean_wind_speed(profile, h);
      const double sigma = api_turbulence_intensity(h) * u;
      const double fp = gust.api_peak_parameter * u / h;
      if (!(fp > 0)) return 0;
      return sigma * sigma / fp * std::pow(1 + 1.5 * f / fp, -5.0 / 3.0);
    }
    case GustSpectrumKind::npd: {
      // ISO 19901-1 eq. A.7-3 (Frøya): U0 the one-hour mean at 10 m of the NPD profile.
      const double u0 = profile.kind == WindProfileKind::npd ? profile.reference_speed : mean_wind_speed(profile, 10.0);
      if (!(u0 > 0)) return 0;
      const double n = 0.468;
      const double ft = 172 * f * std::pow(h / 10, 2.0 / 3.0) * std::pow(u0 / 10, -0.75);
      return 320 * std::pow(u0 / 10, 2) * std::pow(h / 10, 0.45) / std::pow(1 + std::pow(ft, n), 5 / (3 * n));
    }
    case GustSpectrumKind::harris: {
      const double u10 = mean_wind_speed(profile, 10.0), l = 1800.0;
      if (!(u10 > 0)) return 0;
      const double x = f * l / u10;
      return 4 * gust.surface_drag_coefficient * u10 * u10 * (l / u10) / std::pow(2 + x * x, 5.0 / 6.0);
    }
    case GustSpectrumKind::davenport: {
      const double u10 = mean_wind_speed(profile, 10.0), l = 1200.0;
      if (!(u10 > 0)) return 0;
      const double x = f * l / u10;
      return 4 * gust.surface_drag_coefficient * u10 * u10 * x * x / (f * std::pow(1 + x * x, 4.0 / 3.0));
    }
  }
  return 0;
}

double gust_spectrum(const GustSpectrum& gust, const WindProfile& profile, double omega, double z) {
  return gust_spectrum_hz(gust, profile, omega / (2 * pi), z) / (2 * pi);
}

Vec6 mean_wind_load(const WindModel& wind, const Vec3& ref) {
  Vec6 load = Vec6::Zero();
  if (wind.empty()) return load;
  const Vec3 e = wind_unit(wind.direction_deg);
  for (const WindArea& a : wind.areas) {
    const double u = mean_wind_speed(wind.profile, a.centre.z());
    load += 0.5 * wind.air_density * a.shape_coefficient * a.area * u * u * generalised(e, a.centre - ref);
  }
  return load;
}

Mat6 aerodynamic_damping(const WindModel& wind, const Vec3& ref) {
  Mat6 b = Mat6::Zero();
  if (wind.empty()) return b;
  const Vec3 e = wind_unit(wind.direction_deg);
  Mat3 plane = Mat3::Identity();
  plane(2, 2) = 0;  // the wind is horizontal: a vertical velocity changes neither |u| nor its direction to first order
  const Mat3 shape = plane + e * e.transpose();
  for (const WindArea& a : wind.areas) {
    const double u = mean_wind_speed(wind.profile, a.centre.z());
    const Eigen::Matrix<double, 3, 6> j = point_jacobian(a.centre - ref);
    b += j.transpose() * (0.5 * wind.air_density * a.shape_coefficient * a.area * u * shape) * j;
  }
  return b;
}

Mat6 wind_force_spectrum(const WindModel& wind, const Vec3& ref, double omega) {
  if (wind.empty() || wind.gust.kind == GustSpectrumKind::none) return Mat6::Zero();
  const Vec3 e = wind_unit(wind.direction_deg);
  Vec6 q = Vec6::Zero();
  for (const WindArea& a : wind.areas) {
    const double u = mean_wind_speed(wind.profile, a.centre.z());
    const double s = gust_spectrum(wind.gust, wind.profile, omega, a.centre.z());
    q += wind.air_density * a.shape_coefficient * a.area * u * std::sqrt(s) * generalised(e, a.centre - ref);
  }
  return q * q.transpose();
}

}  // namespace tethys::motion
