#include "hybrid/inertia_loads.hpp"

namespace tethys::hybrid {

namespace {

using cdouble = std::complex<double>;

double length(const MemberAxis& axis) { return (axis.end_b - axis.end_a).norm(); }

}  // namespace

Mat6 line_mass_matrix(const MemberAxis& axis, const Vec3& reference_point) {
  Mat6 m = Mat6::Zero();
  const double l = length(axis);
  const double mass = axis.mass_per_length * l;
  if (!(mass > 0)) return m;
  const Vec3 c = 0.5 * (axis.end_a + axis.end_b) - reference_point;
  const Vec3 e = (axis.end_b - axis.end_a) / l;
  const Mat3 cx = cross_matrix(c);
  // M = [m I, −m [c]×; m [c]×, I_c − m [c]×[c]×], the rod's I_c = m L²/12 (I − e eᵀ).
  m.topLeftCorner<3, 3>() = mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass * cx;
  m.bottomLeftCorner<3, 3>() = mass * cx;
  m.bottomRightCorner<3, 3>() = mass * l * l / 12.0 * (Mat3::Identity() - e * e.transpose()) - mass * cx * cx;
  return m;
}

InertiaLoad inertia_load(const MemberAxis& axis, double omega, const Vec6c& motions, const Vec3& reference_point) {
  InertiaLoad out;
  out.centre = 0.5 * (axis.end_a + axis.end_b);
  const double l = length(axis);
  const double mass = axis.mass_per_length * l;
  if (!(mass > 0)) return out;
  const Vec3 e = (axis.end_b - axis.end_a) / l;
  const Vec3c translation = motions.head<3>(), rotation = motions.tail<3>();
  // Motion of the centre: ξ_t + ξ_r × (c − r₀), by the cross matrix (Eigen's complex cross()
  // conjugates its result).
  const Vec3c centre_motion = translation - cross_matrix(out.centre - reference_point).cast<cdouble>() * rotation;
  const double w2 = omega * omega;
  out.force = w2 * mass * centre_motion;
  const Vec3c axial = e.cast<cdouble>() * (e.cast<cdouble>().transpose() * rotation)(0);
  out.moment = w2 * mass * l * l / 12.0 * (rotation - axial);
  return out;
}

double member_mass(const std::vector<MemberAxis>& axes) {
  double total = 0;
  for (const MemberAxis& a : axes) total += a.mass_per_length * length(a);
  return total;
}

}  // namespace tethys::hybrid
