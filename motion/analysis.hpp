// The motion analysis in SEAFLOATER's order (seed 000): static offset under the mean loads, natural
// periods at the offset (with and without one third of the tether mass lumped at the tops), Oran's
// continuous-tether modes, the frequency grid with resonance frequencies inserted, RAOs with
// linearised drag, and the transfer functions. What `tethys analyse` will call once the model
// reader fills a MotionModel. docs/motion_theory.md.
#pragma once

#include "motion/natural_periods.hpp"
#include "motion/oran.hpp"
#include "motion/rao.hpp"
#include "motion/transfer_functions.hpp"

#include <vector>

namespace tethys::motion {

struct AnalysisOptions {
  StaticLoads loads;                  ///< mean loads for the static offset (and its current)
  StaticOptions statics;
  NaturalPeriodOptions natural;
  RaoOptions rao;                     ///< grid, headings, drag linearisation, spectrum, load factor;
                                      ///< rao.current empty: the static current is used
  bool insert_resonance_frequencies{true};  ///< seed 000: 21 around each period in [1.5, 25] s
  int per_resonance{21};
  double resonance_half_width{0.1};
  int tether_modes{3};                ///< secondary modes of each kind per tether
  std::vector<ResponsePoint> points;       ///< motion/velocity/acceleration transfer functions
  std::vector<ResponsePoint> deck_points;  ///< relative vertical motion (air gap)
                                           ///< (both body points at the mean position, moved to the offset)
};

struct AnalysisResult {
  StaticResult statics;
  NaturalPeriods natural_periods;          ///< rigid body on weightless tethers
  NaturalPeriods natural_periods_lumped;   ///< one third of each tether's mass at its top (Oran)
  OranSystem oran_system;
  OranResult oran;
  std::vector<TetherModeRow> tether_modes;
  RaoResult raos;
  ResponseTable transfer_functions;
};

/// Runs the analysis of `model` with the BEM results `hydro` (environment and reference point from
/// it). Throws InputError if the reference points differ or the input is invalid (named), and
/// std::invalid_argument for inconsistent options (see solve_raos).
[[nodiscard]] AnalysisResult analyse(const MotionModel& model, const bem::HydroDatabase& hydro,
                                     const AnalysisOptions& options);

}  // namespace tethys::motion
