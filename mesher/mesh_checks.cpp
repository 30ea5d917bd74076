// Mesh pre-flight checks (see mesh_checks.hpp).
#include "mesher/mesh_checks.hpp"

#include "mesher/errors.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tethys {
namespace {

std::string mesh_label(const PanelMesh& mesh) {
  return mesh.name.empty() ? std::string("mesh") : "mesh '" + mesh.name + "'";
}

std::string format(double value) {
  std::ostringstream s;
  s.precision(6);
  s << value;
  return s.str();
}

}  // namespace

Vec3 divergence_volumes(const PanelMesh& mesh) {
  // For a flat panel ∫ x_i n_i dS = n_i * area * centroid_i exactly (x_i is linear on the panel).
  Vec3 v = Vec3::Zero();
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    if (mesh.kind.size() == mesh.size() && mesh.kind[i] == PanelKind::lid) continue;
    const Panel& p = mesh.panels[i];
    v += p.area * p.centroid.cwiseProduct(p.normal);
  }
  return v;
}

std::vector<std::string> check_mesh(const PanelMesh& mesh, const MeshCheckOptions& options) {
  const std::string who = mesh_label(mesh);
  if (mesh.panels.empty()) throw InputError(who + ": the mesh has no panels");
  if (mesh.kind.size() != mesh.size() || mesh.member.size() != mesh.size()) {
    throw InputError(who + ": per-panel arrays (member, kind) do not match the panel count");
  }
  const double tol = options.waterline_tolerance;
  double z_min = std::numeric_limits<double>::infinity();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panels[i];
    const std::string panel = who + ": panel " + std::to_string(i + 1);
    bool finite = p.centroid.allFinite() && p.normal.allFinite() && std::isfinite(p.area);
    for (int k = 0; k < p.vertex_count; ++k) finite = finite && p.vertices[k].allFinite();
    if (!finite) throw InputError(panel + " has a non-finite (NaN or infinite) coordinate");
    // Relative to the panel's own size, so slivers (collinear vertices) are caught at any scale.
    const double tiny = std::numeric_limits<double>::min();
    if (p.area < 1e-10 * std::max(p.diameter * p.diameter, tiny)) {
      throw InputError(panel + " has zero area (collinear or coincident vertices)");
    }
    double z_max = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < p.vertex_count; ++k) {
      z_max = std::max(z_max, p.vertices[k].z());
      z_min = std::min(z_min, p.vertices[k].z());
      lo = lo.cwiseMin(p.vertices[k]);
      hi = hi.cwiseMax(p.vertices[k]);
    }
    // The linear free-surface BEM needs the wetted surface only; a panel above z = 0 is a dry part
    // that was not clipped.
    if (z_max > tol) {
      throw InputError(panel + " lies above the free surface: max z = " + format(z_max) +
                       " m (clip the mesh at z = 0)");
    }
  }
  if (std::isfinite(options.depth) && options.depth < -z_min - tol) {
    throw InputError(who + ": the sea bed z = " + format(-options.depth) + " m lies above the lowest vertex z = " +
                     format(z_min) + " m");
  }

  const Vec3 v = divergence_volumes(mesh);
  const double extent = (hi - lo).maxCoeff();
  const double negligible = 1e-9 * extent * extent * extent;
  // A body standing on the sea bed is closed by it (unpanelled): ∫ z n_z dS is short there.
  const bool on_sea_bed = std::isfinite(options.depth) && z_min <= -options.depth + tol;
  const int used = on_sea_bed ? 2 : 3;
  const double reference = on_sea_bed ? 0.5 * (v.x() + v.y()) : v.z();
  if (reference < -negligible) {
    throw InputError(who + ": the displaced volume comes out negative (" + format(reference) +
                     " m^3): the vertex order seems reversed (normals point into the body)");
  }
  std::vector<std::string> warnings;
  const double largest = v.head(used).cwiseAbs().maxCoeff();
  const double spread = v.head(used).maxCoeff() - v.head(used).minCoeff();
  if (largest > negligible && spread > 0.01 * largest) {
    warnings.push_back(who + ": the volume estimates (integrals of x n_x, y n_y, z n_z) = " + format(v.x()) + ", " +
                       format(v.y()) + ", " + format(v.z()) +
                       " m^3 differ by more than 1%: the mesh is open or its normals are inconsistent");
  }
  return warnings;
}

}  // namespace tethys
