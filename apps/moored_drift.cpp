// See moored_drift.hpp.
#include "apps/moored_drift.hpp"

#include "bem/mean_drift.hpp"
#include "io/wamit_writer.hpp"

#include <cmath>

namespace tethys::cli {

MooredDrift::MooredDrift(const PanelMesh& mesh, const bem::Environment& environment, std::vector<double> heading_deg,
                         const Vec3& reference_point)
    : environment_(environment),
      heading_deg_(std::move(heading_deg)),
      reference_point_(reference_point),
      hull_(bem::hull_panels(mesh)),
      gradient_(hull_) {}

void MooredDrift::keep(const bem::FrequencyResult& result) {
  if (!(result.omega > 0) || std::isinf(result.omega) || result.radiation_potential.size() == 0) return;
  kept_.push_back(result);
}

std::size_t MooredDrift::apply(bem::HydroDatabase& hydro, const motion::RaoResult& raos) const {
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
  std::size_t set = 0;
  for (const bem::FrequencyResult& kept : kept_) {
    std::size_t k = raos.omega.size();
    for (std::size_t i = 0; i < raos.omega.size(); ++i) {
      if (same(raos.omega[i], kept.omega)) k = i;
    }
    if (k == raos.omega.size()) continue;
    std::vector<bem::Vec6c> motions;
    for (const double heading : heading_deg_) {
      for (const motion::HeadingRao& h : raos.headings) {
        if (same(h.heading_deg, heading)) motions.push_back(h.rao.at(k));
      }
    }
    if (motions.size() != heading_deg_.size()) continue;
    bem::FrequencyResult result = kept;
    bem::add_mean_drift(result, hull_, gradient_, environment_, heading_deg_, reference_point_, motions);
    for (bem::FrequencyResult& f : hydro.frequencies) {
      if (!same(f.omega, kept.omega)) continue;
      f.drift_momentum = result.drift_momentum;
      f.drift_pressure = result.drift_pressure;
      ++set;
    }
  }
  return set;
}

void MooredDrift::write(const std::filesystem::path& directory, const std::string& name,
                        const bem::HydroDatabase& hydro) const {
  // The solve wrote the fixed body's drift as it went: start the four files afresh, then append
  // (the writer's append mode leaves NAME.1/.2/.3 as they are).
  for (const char* extension : {".8", ".9", "_fixed.8", "_fixed.9"}) {
    std::error_code ignored;
    std::filesystem::remove(directory / (name + extension), ignored);
  }
  io::WamitWriter writer(directory, name, environment_, heading_deg_, 1.0, true);
  for (const bem::FrequencyResult& f : hydro.frequencies) writer.write_drift(f);
}

}  // namespace tethys::cli
