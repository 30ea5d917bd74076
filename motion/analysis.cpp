// The motion analysis pipeline (see analysis.hpp).
#include "motion/analysis.hpp"

#include "mesher/errors.hpp"

#include <cmath>
#include <numbers>

namespace tethys::motion {

AnalysisResult analyse(const MotionModel& model, const bem::HydroDatabase& hydro, const AnalysisOptions& options) {
  if ((model.reference_point - hydro.reference_point).norm() > 1e-9 * (1 + model.reference_point.norm())) {
    throw InputError("model '" + model.name + "': reference point differs from the hydrodynamic database's");
  }
  const bem::Environment& env = hydro.environment;
  const HydroCoefficients coefficients(hydro);
  AnalysisResult out;
  out.statics = solve_static_offset(model, hydro.hydrostatics, env, options.loads, options.statics);
  const StaticResult& st = out.statics;

  // Natural periods at the offset: M about the reference point, C the tangent stiffness.
  const LinearSystem system = linear_system(model, st, env);
  const auto added = [&](double omega) { return coefficients.added_mass(omega); };
  out.natural_periods = natural_periods(system.mass, system.stiffness, added, options.natural);
  const Mat6 lumped = lumped_tether_mass(model.tethers, st.tethers, st.pose, model.reference_point, env.rho);
  out.natural_periods_lumped = natural_periods(system.mass + lumped, system.stiffness, added, options.natural);

  // Oran's system with each mode's added mass at its own (lumped) period: the full A at the pitch
  // period (moved to the CoG inside oran_system, which needs its couplings), A33 and A11 at theirs.
  const auto added_at = [&](int dof) {
    const double t = out.natural_periods_lumped.modes[dof].period;
    return coefficients.added_mass(std::isfinite(t) ? 2 * std::numbers::pi / t : 0.0);
  };
  if (!model.tethers.empty()) {
    out.oran_system = oran_system(model.tethers, st.tethers, st.pose, model.reference_point, system.mass, added_at(4),
                                  env.rho, env.g);
    out.oran_system.added_mass_heave = added_at(2)(2, 2);
    out.oran_system.added_mass_surge = added_at(0)(0, 0);
    out.oran = oran_analysis(out.oran_system, options.tether_modes);
    out.tether_modes = tether_mode_table(model.tethers, st.tethers, out.oran, options.tether_modes, env.rho, env.g);
  }

  // RAOs on the grid with the resonance frequencies of the system being solved (weightless tethers).
  RaoOptions rao = options.rao;
  if (rao.current.points.empty()) rao.current = options.loads.current;
  if (options.insert_resonance_frequencies) {
    std::vector<double> periods;
    for (const NaturalMode& m : out.natural_periods.modes) periods.push_back(m.period);
    rao.omega = with_resonance_frequencies(rao.omega, periods, options.per_resonance, options.resonance_half_width);
  }
  out.raos = solve_raos(system, coefficients, env, rao);
  // Response points are body points given at the mean position: move them to the offset.
  auto displaced = [&](std::vector<ResponsePoint> points) {
    for (ResponsePoint& p : points) p.point = st.pose.position(p.point, model.reference_point);
    return points;
  };
  out.transfer_functions = transfer_functions(out.raos, system.origin, displaced(options.points), displaced(options.deck_points),
                                              model.tethers, st.tethers, st.pose, model.reference_point, env);
  return out;
}

}  // namespace tethys::motion
