// Rankine source and dipole integrals over flat panels (Newman 1986 eqs. 2.8-2.13, in vector form).
//
// Derivation (checked against quadrature in tests/rankine_test.cpp). In the panel's plane let
// q = ξ - x_p (x_p the projection of x), R = sqrt(|q|^2 + z^2). Gauss's theorem in the plane with
// F = q (R - |z|)/|q|^2, whose in-plane divergence is 1/R, turns S into edge integrals; with
// G = q (sign z - z/R)/|q|^2, whose divergence is z/R^3, the same for Ω. On edge k, q·m_k = d_k is
// constant, ∫ ds/R = L_k, and the two results combine to
//   S = Σ_k d_k L_k - z Ω                                                  (Newman 1986, 2.8)
// The tangential gradient of S is -∮ m/R ds = -Σ_k m_k L_k; its normal part is ∂S/∂z = -Ω.
#include "bem/rankine.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace tethys::bem {
namespace {

// An edge's logarithm is dropped when r_k + r_{k+1} - s_k is this small relative to s_k: x is then
// on the edge segment, where d_k = 0 multiplies the (integrable) singularity.
constexpr double kEdgeTolerance = 1e-14;
// |z| below this times (panel size + |x - v_0|) counts as "on the panel's plane": Ω = 0 (PV).
constexpr double kPlaneTolerance = 1e-12;

}  // namespace

PanelEdges make_panel_edges(const Vec3* vertices, int vertex_count, const Vec3& normal) {
  PanelEdges p;
  p.vertex_count = vertex_count;
  p.normal = normal;
  for (int k = 0; k < vertex_count; ++k) p.vertices[k] = vertices[k];
  for (int k = 0; k < vertex_count; ++k) {
    const Vec3 edge = p.vertices[k + 1 < vertex_count ? k + 1 : 0] - p.vertices[k];
    const double s = edge.norm();
    p.edge_length[k] = s;
    p.edge_normal[k] = s > 0 ? Vec3(edge.cross(normal) / s) : Vec3::Zero();
    p.size = std::max(p.size, s);
  }
  for (int k = 1; k + 1 < vertex_count; ++k) {
    p.fan_double_area[k - 1] = (p.vertices[k] - p.vertices[0]).cross(p.vertices[k + 1] - p.vertices[0]).dot(normal);
  }
  return p;
}

PanelEdges make_panel_edges(const Panel& panel) {
  return make_panel_edges(panel.vertices.data(), panel.vertex_count, panel.normal);
}

RankineIntegrals rankine_integrals(const PanelEdges& p, const Vec3& x) {
  const int nv = p.vertex_count;
  std::array<Vec3, 4> a{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};  // v_k - x
  std::array<double, 4> r{};
  for (int k = 0; k < nv; ++k) {
    a[k] = p.vertices[k] - x;
    r[k] = a[k].norm();
  }
  const double z = -a[0].dot(p.normal);  // (x - v_0)·n: height of x above the plane

  // Edge sums Σ d_k L_k and Σ m_k L_k. L_k = ln(1 + 2 s/(r_k + r_{k+1} - s)), via log1p so that
  // far field points (L_k ~ s/r) keep full relative accuracy.
  double sum_dl = 0.0;
  Vec3 sum_ml = Vec3::Zero();
  for (int k = 0; k < nv; ++k) {
    const int k1 = k + 1 < nv ? k + 1 : 0;
    const double s = p.edge_length[k];
    const double gap = r[k] + r[k1] - s;
    if (!(gap > kEdgeTolerance * s)) continue;
    const double log_k = std::log1p(2.0 * s / gap);
    sum_dl += a[k].dot(p.edge_normal[k]) * log_k;
    sum_ml += log_k * p.edge_normal[k];
  }

  // Signed solid angle, Van Oosterom & Strackee (1983): for the triangle (v_0, v_k, v_{k+1}),
  // tan(Ω_t/2) = a_0·(a_k × a_{k+1}) / (r_0 r_k r_{k+1} + (a_0·a_k) r_{k+1} + (a_0·a_{k+1}) r_k
  // + (a_k·a_{k+1}) r_0). For a planar triangle a_0·(a_k × a_{k+1}) = -z × (2 area): exact from the
  // precomputed area, and our Ω (> 0 on the normal side) is minus theirs, hence the numerator +z 2A.
  // The fan's half-angles are summed as arguments of a complex product, (d_1 + i n_1)(d_2 + i n_2),
  // so a quad costs one atan2: exact because |Ω| < 2π for x off the plane, |Ω/2| < π.
  double omega = 0.0;
  if (std::abs(z) > kPlaneTolerance * (p.size + r[0])) {
    double im = 0.0, re = 1.0;
    for (int k = 1; k + 1 < nv; ++k) {
      const double numerator = z * p.fan_double_area[k - 1];
      const double denominator = r[0] * r[k] * r[k + 1] + a[0].dot(a[k]) * r[k + 1] +
                                 a[0].dot(a[k + 1]) * r[k] + a[k].dot(a[k + 1]) * r[0];
      const double re_next = re * denominator - im * numerator;
      im = re * numerator + im * denominator;
      re = re_next;
    }
    omega = 2.0 * std::atan2(im, re);
  }

  RankineIntegrals out;
  out.source = sum_dl - z * omega;
  out.source_gradient = -sum_ml - omega * p.normal;
  out.dipole = omega;
  return out;
}

RankineIntegrals rankine_integrals(const Vec3* vertices, int vertex_count, const Vec3& normal, const Vec3& x) {
  return rankine_integrals(make_panel_edges(vertices, vertex_count, normal), x);
}

RankineIntegrals rankine_integrals(const Panel& panel, const Vec3& x) {
  return rankine_integrals(make_panel_edges(panel), x);
}

Panel reflected_panel(const Panel& panel, double z0) {
  const auto mirror = [z0](const Vec3& v) { return Vec3(v.x(), v.y(), 2.0 * z0 - v.z()); };
  Panel image = panel;
  for (int k = 0; k < panel.vertex_count; ++k) {
    image.vertices[k] = mirror(panel.vertices[panel.vertex_count - 1 - k]);
  }
  image.centroid = mirror(panel.centroid);
  image.normal = Vec3(panel.normal.x(), panel.normal.y(), -panel.normal.z());
  return image;
}

}  // namespace tethys::bem
