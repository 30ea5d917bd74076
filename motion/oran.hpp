// Continuous tethers after Oran (1983, OTC 4640, seed 002): the tether–platform system as an
// elastic bar (axial) or a taut string (lateral) with the platform as a mass at the top. Frequency
// equation (λL) tan(λL) = β; principal heave/pitch/surge periods exact, with one third of the tether
// mass lumped at the top, and with weightless tethers; periods of the secondary (tether) modes;
// the tether/platform weight ratio. docs/motion_theory.md §4.
#pragma once

#include "motion/rigid_body.hpp"
#include "motion/tethers.hpp"

#include <vector>

namespace tethys::motion {

/// n-th positive root (n = 1, 2, ...) of x tan x = beta (beta ≥ 0), in [(n−1)π, (n−1)π + π/2).
/// beta = 0 gives (n−1)π. Throws std::invalid_argument for beta < 0 or n < 1.
[[nodiscard]] double oran_root(double beta, int n);

/// α1 = ω(tether mass included)/ω(tether mass ignored) = x1/√β (Oran eqs. 8–10); 1 at β = 0.
[[nodiscard]] double oran_alpha_exact(double beta);
/// α1 with one third of the tether mass lumped at the top: 1/√(1 + β/3) (Oran eq. 12).
[[nodiscard]] double oran_alpha_lumped(double beta);

/// The tether system as a whole (sums over the tethers) and the platform, in Oran's notation.
struct OranSystem {
  double platform_mass{0};            ///< Mp [kg]
  double added_mass_heave{0};         ///< Mav [kg]
  double added_mass_surge{0};         ///< Mah [kg]
  double pitch_inertia{0};            ///< Ip about the pitch axis through the reference point [kg m²]
  double added_inertia_pitch{0};      ///< Ia [kg m²]
  double moment_arm{0};               ///< b: half the distance between opposite tether sets [m]
  double length{0};                   ///< L [m]
  double axial_stiffness{0};          ///< EA of all tethers [N]
  double mass_per_length{0};          ///< structural mass of all tethers per unit length (mA, ρ) [kg/m]
  double added_mass_per_length{0};    ///< ρa = Σ Ca ρw π D²/4 [kg/m]
  double mean_effective_tension{0};   ///< T0, all tethers, at mid-length (Oran eq. 20) [N]
};

/// One principal mode three ways.
struct OranPeriods {
  double beta{0};        ///< tether mass / platform (plus added) mass of this mode
  double weightless{0};  ///< tethers as massless springs [s]
  double lumped{0};      ///< one third of the tether mass at the top [s] (Oran eqs. 12, 28, 35)
  double exact{0};       ///< first root of (λL)tan(λL) = β [s]
};

struct OranResult {
  double weight_ratio{0};         ///< μt = Mt/Mp (Oran eq. 30)
  double added_mass_ratio{0};     ///< μa = Mav/Mp (Oran eq. 29)
  OranPeriods heave, pitch, surge;
  /// Secondary modes n = 2, 3, ...: exact roots of the frequency equation and the fixed–fixed
  /// approximation λL = (n−1)π (Oran eqs. 13–14 axial, 25 lateral) [s].
  std::vector<double> axial_secondary_exact, axial_secondary_approx;
  std::vector<double> lateral_secondary_exact, lateral_secondary_approx;
};

/// Oran's analysis of `system` with `secondary_modes` secondary modes of each kind. Throws
/// std::invalid_argument for non-positive mass, length or stiffness.
[[nodiscard]] OranResult oran_analysis(const OranSystem& system, int secondary_modes = 3);

/// The tether/platform weight ratio μt that gives principal heave period T_ph for tethers of
/// modulus E [Pa], weight density γ [N/m³] and length L [m] with added-mass ratio μa (Oran eqs.
/// 32–33: μt = (1 + μa)/(θ − 1/3), θ = E g T²/(4π² γ L²)); +inf when θ ≤ 1/3 (unreachable).
[[nodiscard]] double oran_required_weight_ratio(double youngs_modulus, double weight_density, double length,
                                                double heave_period, double added_mass_ratio, double g);

/// Oran's system from a model at a tether state (tensions at the static offset): lengths and EA
/// summed, T0 = Σ (T_top − w L/2) with w = (m − ρ π D²/4) g the submerged weight per length; Mp =
/// M33 of `mass_matrix`, Mav = A33 and Mah = A11 of `added_mass` (both about the reference point).
/// Pitch is taken about the centre of gravity (read from the mass matrix): Ip and Ia are M55 and A55
/// moved there, and b² = Σ EA x²/Σ EA with x measured from it.
[[nodiscard]] OranSystem oran_system(const std::vector<Tether>& tethers, const std::vector<TetherState>& states,
                                     const Pose& pose, const Vec3& ref, const Mat6& mass_matrix,
                                     const Mat6& added_mass, double rho, double g);

/// Secondary-mode periods of one tether [s] for the system's β (axial uses the axial β, lateral the
/// lateral): exact roots n = 2..count+1 of x tan x = β with ω = x c/L, c = √(EA/m) axial and √(T0/(m+ma))
/// lateral, T0 this tether's mid-length effective tension.
struct TetherModes {
  std::vector<double> axial;
  std::vector<double> lateral;
};
[[nodiscard]] TetherModes tether_secondary_modes(const Tether& tether, const TetherState& state,
                                                 double beta_axial, double beta_lateral, int count, double rho,
                                                 double g);

/// One row of tether_modes.csv: tether name, kind ("axial" or "lateral"), order n as in Oran (n = 1
/// is the principal platform mode, reported with the natural periods; n ≥ 2 the secondary modes).
struct TetherModeRow {
  std::string tether;
  std::string kind;
  int order{2};
  double period_s{0};
};

/// Secondary modes of every tether (`count` of each kind) for Oran's system β's, as table rows.
[[nodiscard]] std::vector<TetherModeRow> tether_mode_table(const std::vector<Tether>& tethers,
                                                           const std::vector<TetherState>& states,
                                                           const OranResult& system, int count, double rho, double g);

}  // namespace tethys::motion
