// Wind: the mean speed profile (power law, logarithmic, NPD/Frøya), the gust (turbulence) spectra of
// API RP 2A, NPD/Frøya (ISO 19901-1), Harris and Davenport, and the wind load on projected areas
// with shape coefficients: mean force, aerodynamic damping and the gust force spectrum.
// docs/motion_theory.md §14. SI; z up from the still-water level; a wind "direction" is where the
// wind goes, counter-clockwise from +x, like a wave heading.
#pragma once

#include "motion/model.hpp"

#include <string>
#include <vector>

namespace tethys::motion {

enum class WindProfileKind {
  power,        ///< U(z) = U_ref (z/z_ref)^α (DNV-RP-C205 §2.3.2: α ≈ 0.12 over open sea)
  logarithmic,  ///< U(z) = U_ref ln(z/z0)/ln(z_ref/z0) (DNV-RP-C205 §2.3.2, z0 = 1e-4 m open sea)
  npd,          ///< U(z) = U0 [1 + C ln(z/10)], C = 0.0573 √(1 + 0.15 U0) (ISO 19901-1 eq. A.7-1; z_ref = 10 m)
};

/// One-hour mean wind speed profile.
struct WindProfile {
  WindProfileKind kind{WindProfileKind::npd};
  double reference_speed{0};      ///< one-hour mean at reference_height [m/s] (NPD: at 10 m)
  double reference_height{10.0};  ///< [m]
  double power_exponent{0.12};    ///< α of the power law [-]
  double roughness_length{1e-4};  ///< z0 of the log law [m]
};

/// Mean speed [m/s] at height z [m] (z below 1 m is evaluated at 1 m: the profiles are not meant
/// for the splash zone). Throws std::invalid_argument for a negative speed or a bad parameter.
[[nodiscard]] double mean_wind_speed(const WindProfile& profile, double z);

enum class GustSpectrumKind {
  none,       ///< steady wind: no gust response
  api,        ///< API RP 2A-WSD §2.3.2: S = σ²/f_p (1 + 1.5 f/f_p)^(−5/3), σ = I(z) U(z), f_p = a U(z)/z
  npd,        ///< NPD/Frøya, ISO 19901-1 eq. A.7-3: S = 320 (U0/10)² (z/10)^0.45 (1 + f̃^n)^(−5/3n)
  harris,     ///< Harris (1971): S = 4 κ U10² (L/U10) (2 + (f L/U10)²)^(−5/6), L = 1800 m
  davenport,  ///< Davenport (1961): S = 4 κ U10² x²/(f (1 + x²)^(4/3)), x = f L/U10, L = 1200 m
};

struct GustSpectrum {
  GustSpectrumKind kind{GustSpectrumKind::none};
  double surface_drag_coefficient{0.002};  ///< κ of Harris and Davenport (open sea 0.001–0.003) [-]
  double api_peak_parameter{0.025};        ///< a in f_p = a U(z)/z (API: 0.01 ≤ a ≤ 0.1) [-]
};

/// API RP 2A turbulence intensity I(z) = 0.15 (z/20)^−0.125 below 20 m, 0.15 (z/20)^−0.275 above.
[[nodiscard]] double api_turbulence_intensity(double z);

/// One-sided gust spectrum of the longitudinal wind speed at height z [m] for the profile's mean:
/// S_u(f) [m²/s² per Hz] at frequency f [Hz]. GustSpectrumKind::none gives 0.
[[nodiscard]] double gust_spectrum_hz(const GustSpectrum& gust, const WindProfile& profile, double f_hz, double z);
/// The same per rad/s: S_u(ω) = S_u(f = ω/2π)/(2π) [m²/s² per rad/s].
[[nodiscard]] double gust_spectrum(const GustSpectrum& gust, const WindProfile& profile, double omega, double z);

/// A projected area exposed to the wind (topsides, deck, column parts above water).
struct WindArea {
  std::string name;
  double area{0};               ///< projected area normal to the wind [m²] (the same from every direction)
  double shape_coefficient{1};  ///< C_s [-] (DNV-RP-C205 §5; API RP 2A §2.3.2)
  Vec3 centre{Vec3::Zero()};    ///< centre of pressure at the mean position [m] (z: its height)
};

struct WindModel {
  WindProfile profile;
  GustSpectrum gust;
  double direction_deg{0};      ///< where the wind goes [deg]
  double air_density{1.226};    ///< ρ_a [kg/m³] (DNV-RP-C205 §5.1)
  std::vector<WindArea> areas;
  [[nodiscard]] bool empty() const { return areas.empty() || !(profile.reference_speed > 0); }
};

/// Mean wind load Σ ½ ρ_a C_s A U(z)² e_w on the areas as (force, moment about `ref`) [N, N m].
[[nodiscard]] Vec6 mean_wind_load(const WindModel& wind, const Vec3& ref);

/// Aerodynamic damping: ∂/∂v of ½ρ_a C_s A |U e_w − v|(U e_w − v) at v = 0 is −½ρ_a C_s A U (I + e_w e_wᵀ)
/// in the horizontal plane (twice as much along the wind as across it), as a 6×6 about `ref` [SI].
[[nodiscard]] Mat6 aerodynamic_damping(const WindModel& wind, const Vec3& ref);

/// Spectral matrix of the gust load [N² per rad/s, ...] at ω: the linearised fluctuating force
/// ρ_a C_s A U(z) u(z, t) e_w on each area, the gusts at all areas taken as fully coherent (a
/// conservative choice for a platform much smaller than the gusts), S_F = q qᵀ, q = Σ g_a √S_u(ω, z_a).
[[nodiscard]] Mat6 wind_force_spectrum(const WindModel& wind, const Vec3& ref, double omega);

}  // namespace tethys::motion
