// Rigid-body matrices and pose algebra (see rigid_body.hpp and docs/motion_theory.md §1–2).
#include "motion/rigid_body.hpp"

#include <Eigen/Geometry>

#include <stdexcept>

namespace tethys::motion {

Mat3 skew(const Vec3& a) {
  Mat3 s;
  s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return s;
}

Vec3 Pose::rotation_vector() const {
  const Eigen::AngleAxisd aa(rotation);
  return aa.angle() * aa.axis();
}

Vec6 Pose::displacement() const {
  Vec6 d;
  d << translation, rotation_vector();
  return d;
}

Pose Pose::incremented(const Vec6& dx) const {
  Pose p;
  p.translation = translation + dx.head<3>();
  const Vec3 dtheta = dx.tail<3>();
  const double angle = dtheta.norm();
  const Mat3 step = angle > 0 ? Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix() : Mat3::Identity();
  p.rotation = step * rotation;
  return p;
}

Eigen::Matrix<double, 3, 6> point_jacobian(const Vec3& arm) {
  Eigen::Matrix<double, 3, 6> j;
  j << Mat3::Identity(), -skew(arm);
  return j;
}

MassProperties MassProperties::from_radii_of_gyration(double mass, const Vec3& centre_of_gravity,
                                                      const Vec3& radii_of_gyration) {
  MassProperties m;
  m.mass = mass;
  m.centre_of_gravity = centre_of_gravity;
  m.inertia_about_cog = (mass * radii_of_gyration.array().square()).matrix().asDiagonal();
  return m;
}

MassProperties combine(const std::vector<MassProperties>& parts) {
  MassProperties total;
  Vec3 moment = Vec3::Zero();
  for (const MassProperties& p : parts) {
    total.mass += p.mass;
    moment += p.mass * p.centre_of_gravity;
  }
  if (!(total.mass > 0)) throw std::invalid_argument("combine: total mass must be positive");
  total.centre_of_gravity = moment / total.mass;
  for (const MassProperties& p : parts) {
    // Parallel-axis theorem: I_G' = I_G + m (|d|² I − d dᵀ) = I_G − m [d]×[d]×.
    const Mat3 d = skew(p.centre_of_gravity - total.centre_of_gravity);
    total.inertia_about_cog += p.inertia_about_cog - p.mass * d * d;
  }
  return total;
}

Mat6 rigid_body_mass_matrix(const MassProperties& mass, const Vec3& ref) {
  const Mat3 r = skew(mass.centre_of_gravity - ref);
  Mat6 m = Mat6::Zero();
  m.topLeftCorner<3, 3>() = mass.mass * Mat3::Identity();
  m.topRightCorner<3, 3>() = -mass.mass * r;
  m.bottomLeftCorner<3, 3>() = mass.mass * r;
  m.bottomRightCorner<3, 3>() = mass.inertia_about_cog - mass.mass * r * r;
  return m;
}

Mat6 point_force_stiffness(const Vec3& force, const Vec3& arm, const Mat3& spring) {
  // Q = (f, r × f), r = R(p − ref): δr = δθ × r = −[r]× δθ, δu = δt − [r]× δθ, δf = −S δu;
  // δM = δr × f + r × δf = [f]×[r]× δθ + [r]× δf. K = −∂Q/∂(δt, δθ).
  const Mat3 r = skew(arm), f = skew(force);
  Mat6 k;
  k.topLeftCorner<3, 3>() = spring;
  k.topRightCorner<3, 3>() = -spring * r;
  k.bottomLeftCorner<3, 3>() = r * spring;
  k.bottomRightCorner<3, 3>() = -f * r - r * spring * r;
  return k;
}

Mat6 shift_matrix(const Vec3& d) {
  // u_O = ξ_t,P + ξ_θ × (O − P) = ξ_t,P + [d]× ξ_θ.
  Mat6 t = Mat6::Identity();
  t.topRightCorner<3, 3>() = skew(d);
  return t;
}

Vec6 generalised_force(const Vec3& force, const Vec3& arm) {
  Vec6 q;
  q << force, arm.cross(force);
  return q;
}

Mat6 gravity_stiffness(const MassProperties& mass, double g, const Vec3& ref) {
  // The weight −m g e_z is a dead load at the CoG: the point-force tangent with S = 0 gives exactly
  // WAMIT's gravity terms (−[f]×[r]× = −r fᵀ + (f·r) I).
  return point_force_stiffness(Vec3(0, 0, -mass.mass * g), mass.centre_of_gravity - ref, Mat3::Zero());
}

}  // namespace tethys::motion
