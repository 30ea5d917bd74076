// Both mean-drift methods into the FrequencyResult (see the header).
#include "bem/mean_drift.hpp"

#include "bem/drift.hpp"
#include "bem/near_field_drift.hpp"

namespace tethys::bem {
namespace {

std::vector<Vec6> momentum(const MeanDrift& d) {
  std::vector<Vec6> out;
  for (std::size_t b = 0; b < d.surge.size(); ++b) {
    Vec6 v = Vec6::Zero();
    v(0) = d.surge[b];
    v(1) = d.sway[b];
    v(5) = d.yaw[b];
    out.push_back(v);
  }
  return out;
}

}  // namespace

PanelMesh hull_panels(const PanelMesh& mesh) {
  PanelMesh hull;
  hull.name = mesh.name;
  hull.symmetric_about_xz = mesh.symmetric_about_xz;
  hull.symmetric_about_yz = mesh.symmetric_about_yz;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    if (mesh.kind[i] != PanelKind::lid) hull.add(mesh.panels[i], mesh.member[i], mesh.kind[i]);
  }
  return hull;
}

void add_mean_drift(FrequencyResult& result, const PanelMesh& hull, const SurfaceGradient& gradient,
                    const Environment& environment, const std::vector<double>& heading_deg,
                    const Vec3& reference_point, const std::vector<Vec6c>& floating_motions) {
  result.drift_momentum.fixed = momentum(far_field_mean_drift(hull, result, environment, heading_deg, reference_point));
  result.drift_pressure.fixed = near_field_mean_drift(hull, gradient, result, environment, heading_deg, reference_point);
  if (floating_motions.empty()) {
    result.drift_momentum.floating.clear();
    result.drift_pressure.floating.clear();
    return;
  }
  result.drift_momentum.floating =
      momentum(far_field_mean_drift(hull, result, environment, heading_deg, reference_point, floating_motions));
  result.drift_pressure.floating =
      near_field_mean_drift(hull, gradient, result, environment, heading_deg, reference_point, floating_motions);
}

}  // namespace tethys::bem
