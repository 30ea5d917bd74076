// Second moments of a flat panel about its area centroid (bem/far_moment_correction.hpp).
#include "bem/far_moment_correction.hpp"

namespace tethys::bem {

PanelSecondMoments panel_second_moments(const Panel& panel) {
  // Per triangle (v1, v2, v3) relative to c: ∫ p pᵀ dS = A/12 (Σ v_i v_iᵀ + (Σ v_i)(Σ v_i)ᵀ).
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  const Vec3& c = panel.centroid;
  for (int k = 1; k + 1 < panel.vertex_count; ++k) {
    const Vec3 a = panel.vertices[0] - c, b = panel.vertices[k] - c, d = panel.vertices[k + 1] - c;
    const double area = 0.5 * (b - a).cross(d - a).dot(panel.normal);
    const Vec3 sum = a + b + d;
    M += area / 12.0 * (a * a.transpose() + b * b.transpose() + d * d.transpose() + sum * sum.transpose());
  }
  return {M(0, 0), M(0, 1), M(1, 1), M(0, 2), M(1, 2), M(2, 2)};
}

}  // namespace tethys::bem
