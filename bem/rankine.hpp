// Exact integrals of the Rankine kernel 1/|x - ξ| and of its normal dipole over one flat panel
// (Hess & Smith 1964; Newman 1986, J. Eng. Math. 20, 113-126): the near part of every influence.
#pragma once

#include "mesher/panel_mesh.hpp"

#include <array>

namespace tethys::bem {

/// The three Rankine integrals of one flat panel seen from a field point x (global axes).
struct RankineIntegrals {
  /// S = ∫_panel 1/|x - ξ| dS_ξ [m].
  double source{0};
  /// ∇_x S = -∫ (x - ξ)/|x - ξ|^3 dS_ξ [-]. For x on the panel's plane the normal component is
  /// the principal value 0 (the one-sided limits are ∓2π n; the caller adds the jump).
  Vec3 source_gradient{Vec3::Zero()};
  /// D = ∫_panel ∂/∂n_ξ (1/|x - ξ|) dS_ξ = ∫ n·(x - ξ)/|x - ξ|^3 dS_ξ [-]: the signed solid angle
  /// of the panel seen from x, > 0 when x is on the normal (fluid) side; 0 for x on the panel's
  /// plane (principal value; the limits from the two sides are ±2π inside the panel).
  double dipole{0};
};

/// Per-panel data the Rankine integrals reuse for every field point (no allocation; trivially
/// copyable). Build once per panel with make_panel_edges and keep it next to the mesh.
struct PanelEdges {
  std::array<Vec3, 4> vertices{};        ///< [m], counter-clockwise about `normal`
  std::array<Vec3, 4> edge_normal{};     ///< m_k = e_k × n / s_k: in-plane unit outward normal of edge k
  std::array<double, 4> edge_length{};   ///< s_k = |v_{k+1} - v_k| [m]
  std::array<double, 2> fan_double_area{};  ///< 2 × signed area of triangle (v_0, v_k, v_{k+1}), k = 1, 2 [m^2]
  Vec3 normal{Vec3::Zero()};             ///< unit normal n (out of the body)
  double size{0};                        ///< longest edge [m]; scales the on-plane tolerance
  int vertex_count{0};                   ///< 3 or 4
};

/// Precomputes the edge data of a flat polygon with 3 or 4 vertices, counter-clockwise about the
/// unit `normal`.
[[nodiscard]] PanelEdges make_panel_edges(const Vec3* vertices, int vertex_count, const Vec3& normal);
[[nodiscard]] PanelEdges make_panel_edges(const Panel& panel);

/// S, ∇S and D of the panel seen from the field point x [m], exact for a flat polygon:
///   S = Σ_k d_k L_k - z Ω,  ∇S = -Σ_k m_k L_k - n Ω,  D = Ω,
/// with d_k = (v_k - x)·m_k, L_k = ln((r_k + r_{k+1} + s_k)/(r_k + r_{k+1} - s_k)), r_k = |x - v_k|,
/// z = (x - v_0)·n and Ω the signed solid angle (Van Oosterom & Strackee 1983 on the fan from v_0).
/// Finite everywhere: for x on an edge segment (or at a vertex) that edge's logarithm is dropped
/// (its coefficient d_k vanishes there; only the tangential ∇S is truly log-singular).
[[nodiscard]] RankineIntegrals rankine_integrals(const PanelEdges& edges, const Vec3& x);
/// Same, for a polygon given by its vertices (3 or 4, CCW about the unit normal) [m].
[[nodiscard]] RankineIntegrals rankine_integrals(const Vec3* vertices, int vertex_count, const Vec3& normal,
                                                 const Vec3& x);
/// Same, for a mesh panel.
[[nodiscard]] RankineIntegrals rankine_integrals(const Panel& panel, const Vec3& x);

/// Image of a panel in the horizontal plane z = z0 [m] (z -> 2 z0 - z), vertex order reversed so
/// the polygon is counter-clockwise about the mirrored normal (n_x, n_y, -n_z). With z0 = 0 it
/// gives the 1/r' image of the free surface; with z0 = -h that of the sea bed.
[[nodiscard]] Panel reflected_panel(const Panel& panel, double z0);

}  // namespace tethys::bem
