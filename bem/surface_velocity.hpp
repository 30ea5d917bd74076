// Fluid velocity on the body surface from panel-centroid potentials: the tangential gradient by
// weighted least squares over the neighbouring centroids, the normal part from the boundary
// condition. Used by the near-field (pressure-integration) drift.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <Eigen/Core>

#include <vector>

namespace tethys::bem {

/// The linear map from centroid values to the tangential gradient at each centroid, built once per
/// mesh: ∇_t f(i) = Σ_j w_ij (f_j − f_i) over the panels j sharing a vertex with i (across sharp
/// edges too: at a bilge this measured far better than a one-sided fit, docs/theory.md §11). Each
/// w_ij is the weighted least-squares fit of a plane (weights 1/d², d the centroid distance, the
/// offsets projected on i's tangent plane).
class SurfaceGradient final {
 public:
  /// Vertices closer than 1e-6 of the mesh size are the same vertex (meshes need not share them).
  explicit SurfaceGradient(const PanelMesh& mesh);
  /// Tangential gradient at every centroid of the per-panel values `f` [units of f per m], global axes.
  [[nodiscard]] std::vector<Eigen::Vector3cd> tangential(const Eigen::VectorXcd& f) const;
  /// Panels whose fit had fewer than two independent directions (gradient zero there).
  [[nodiscard]] std::size_t unresolved() const { return unresolved_; }

 private:
  struct Term {
    Eigen::Index neighbour;
    Vec3 weight;
  };
  std::vector<std::vector<Term>> terms_;
  std::size_t unresolved_{0};
};

}  // namespace tethys::bem
