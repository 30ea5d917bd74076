// Hydrostatics from surface integrals over the wetted hull (Gauss divergence theorem), exact per
// flat panel: the integrands are polynomials of degree ≤ 2 in ξ, integrated with the order-2
// Gauss rule of quadrature_points (exact for them on triangles and flat quadrilaterals).
//
// The hull is open at the waterplane z = 0; the missing lid there has outward normal +z. Every
// integral below uses a field whose flux through that lid is known, so no lid is needed:
//   volume       V     = ∫ z n_z dS                 (z = 0 on the lid: no flux)
//   buoyancy     V x_B = ∫ x z n_z dS,  V y_B = ∫ y z n_z dS,  V z_B = ∫ (z^2/2) n_z dS
//   waterplane   ∫∫ f(x, y) dA = -∫ f n_z dS        (∮ f n_z dS = 0 over the closed surface)
// V_x = ∫ x n_x dS and V_y = ∫ y n_y dS are reported too (n_x = n_y = 0 on the lid): the three
// agree on a watertight hull, and their spread measures how open it is elsewhere.
#include "bem/hydrostatics.hpp"

namespace tethys::bem {
namespace {

// Running surface integrals, all about the reference point (x', y', z') = ξ - x_ref.
struct Moments {
  Vec3 volume_xyz{Vec3::Zero()};  // ∫ x' n_x, ∫ y' n_y, ∫ z n_z
  Vec3 buoyancy_moment{Vec3::Zero()};  // ∫ x' z n_z, ∫ y' z n_z, ∫ (z^2/2) n_z  (= V (x_B - x_ref), ...)
  double area{0};        // ∫∫ dA
  double first_x{0};     // ∫∫ x' dA
  double first_y{0};     // ∫∫ y' dA
  double second_xx{0};   // ∫∫ x'^2 dA
  double second_yy{0};   // ∫∫ y'^2 dA
  double second_xy{0};   // ∫∫ x' y' dA
};

}  // namespace

Hydrostatics compute_hydrostatics(const PanelMesh& mesh, double rho, double g, const Vec3& reference_point) {
  Moments m;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    if (mesh.kind[i] == PanelKind::lid) continue;  // the interior lid is not wetted hull
    const Vec3& n = mesh.panels[i].normal;
    for (const QuadraturePoint& q : quadrature_points(mesh.panels[i], 2)) {
      const double x = q.point.x() - reference_point.x();
      const double y = q.point.y() - reference_point.y();
      const double z = q.point.z();  // absolute: the waterplane is z = 0 whatever the reference
      const double w = q.weight;
      m.volume_xyz += w * Vec3(x * n.x(), y * n.y(), z * n.z());
      m.buoyancy_moment += (w * n.z() * z) * Vec3(x, y, 0.5 * z);
      const double wa = -w * n.z();  // dA of the waterplane, projected through the hull
      m.area += wa;
      m.first_x += wa * x;
      m.first_y += wa * y;
      m.second_xx += wa * x * x;
      m.second_yy += wa * y * y;
      m.second_xy += wa * x * y;
    }
  }

  Hydrostatics h;
  h.volume_xyz = m.volume_xyz;
  h.volume = m.volume_xyz.z();  // V_z: consistent with the z-divergence forms of x_B, y_B, z_B
  const double v = h.volume;
  // Moments about the reference point: V (x_B - x_ref), V (y_B - y_ref), V (z_B - z_ref).
  const Vec3 vb(m.buoyancy_moment.x(), m.buoyancy_moment.y(), m.buoyancy_moment.z() - v * reference_point.z());
  h.centre_of_buoyancy = v != 0 ? Vec3(m.buoyancy_moment.x() / v + reference_point.x(),
                                       m.buoyancy_moment.y() / v + reference_point.y(), m.buoyancy_moment.z() / v)
                                : reference_point;
  h.waterplane_area = m.area;
  h.waterplane_centre = m.area != 0 ? Vec3(reference_point.x() + m.first_x / m.area,
                                           reference_point.y() + m.first_y / m.area, 0.0)
                                    : Vec3(reference_point.x(), reference_point.y(), 0.0);
  h.waterplane_ixx = m.second_yy;
  h.waterplane_iyy = m.second_xx;
  h.waterplane_ixy = m.second_xy;

  // Buoyancy and waterplane restoring, WAMIT User Manual §3.1 (Newman, Marine Hydrodynamics
  // §6.16), without the body-mass terms (m g z_G etc.), about the reference point.
  const double rg = rho * g;
  Mat6& c = h.stiffness;
  c(2, 2) = rg * m.area;
  c(2, 3) = c(3, 2) = rg * m.first_y;
  c(2, 4) = c(4, 2) = -rg * m.first_x;
  c(3, 3) = rg * (m.second_yy + vb.z());
  c(4, 4) = rg * (m.second_xx + vb.z());
  c(3, 4) = c(4, 3) = -rg * m.second_xy;
  c(3, 5) = -rg * vb.x();
  c(4, 5) = -rg * vb.y();
  return h;
}

}  // namespace tethys::bem
