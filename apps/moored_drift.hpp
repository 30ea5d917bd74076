// The mean drift with the motions the analysis found (tethers, drag, the assembled body), rather
// than with the body held fixed or floating freely: `tethys analyse` keeps each frequency's panel
// potentials while the BEM runs, and once the motion stage has its RAOs it recomputes the drift
// both ways (far field: momentum, near field: pressure; bem/mean_drift) with those motions. The
// slow-drift statistics then use it, and NAME.8/.9 hold it (NAME_fixed.8/.9 the fixed body's), as
// `tethys solve --cog` writes the freely floating body's. Memory: the hull potentials, N (6 + the
// headings) complex numbers per frequency.
#pragma once

#include "bem/results.hpp"
#include "bem/surface_velocity.hpp"
#include "mesher/panel_mesh.hpp"
#include "motion/rao.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace tethys::cli {

class MooredDrift final {
 public:
  /// `mesh` is the solver's mesh (lid panels are dropped); headings and reference point as solved.
  MooredDrift(const PanelMesh& mesh, const bem::Environment& environment, std::vector<double> heading_deg,
              const Vec3& reference_point);

  /// Keeps what the drift needs of one solved frequency (its potentials and excitation).
  void keep(const bem::FrequencyResult& result);

  /// Sets the `floating` drift sets of each frequency of `hydro` that was kept (matched by ω,
  /// 1e-9 relative) to the drift with the RAOs of `raos` at that ω (headings matched by value);
  /// the fixed sets are recomputed alike. Returns the number of frequencies set. A frequency or
  /// heading `raos` lacks is left as it was.
  std::size_t apply(bem::HydroDatabase& hydro, const motion::RaoResult& raos) const;

  /// Rewrites DIR/NAME.8 and NAME.9 (with the motions) and NAME_fixed.8/.9 from `hydro`'s drift.
  void write(const std::filesystem::path& directory, const std::string& name, const bem::HydroDatabase& hydro) const;

 private:
  bem::Environment environment_;
  std::vector<double> heading_deg_;
  Vec3 reference_point_;
  PanelMesh hull_;
  bem::SurfaceGradient gradient_;
  std::vector<bem::FrequencyResult> kept_;
};

}  // namespace tethys::cli
