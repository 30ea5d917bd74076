#include "hybrid/member_axes.hpp"

#include <algorithm>
#include <cmath>

namespace tethys::hybrid {

double MemberAxis::section_area(double t) const {
  const double ra = std::sqrt(section_area_a), rb = std::sqrt(section_area_b);
  const double r = ra + t * (rb - ra);
  return r * r;
}

const MemberAxis* find_axis(const std::vector<MemberAxis>& axes, int id) {
  for (const MemberAxis& axis : axes) {
    if (axis.id == id) return &axis;
  }
  return nullptr;
}

Mat3 cross_matrix(const Vec3& r) {
  Mat3 s;
  s << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return s;
}

WettedAxis wetted_part(const MemberAxis& axis, double depth) {
  // Clip the segment a + t (b - a), t in [0, 1], to -depth <= z <= 0.
  const double za = axis.end_a.z(), zb = axis.end_b.z();
  double t0 = 0, t1 = 1;
  const auto clip_below = [&](double level) {  // keep z <= level
    if (za > level && zb > level) { t0 = 1; t1 = 0; return; }
    if (za > level) t0 = std::max(t0, (za - level) / (za - zb));
    if (zb > level) t1 = std::min(t1, (level - za) / (zb - za));
  };
  const auto clip_above = [&](double level) {  // keep z >= level
    if (za < level && zb < level) { t0 = 1; t1 = 0; return; }
    if (za < level) t0 = std::max(t0, (level - za) / (zb - za));
    if (zb < level) t1 = std::min(t1, (za - level) / (za - zb));
  };
  clip_below(0.0);
  if (std::isfinite(depth)) clip_above(-depth);
  WettedAxis w;
  if (!(t1 > t0)) return w;
  const Vec3 d = axis.end_b - axis.end_a;
  w.t_a = t0;
  w.t_b = t1;
  w.a = axis.end_a + t0 * d;
  w.b = axis.end_a + t1 * d;
  w.length = (w.b - w.a).norm();
  return w;
}

std::vector<double> segment_bounds(const MemberAxis& axis, const WettedAxis& wetted) {
  const int n = std::max(1, axis.segments);
  std::vector<double> lengths(static_cast<std::size_t>(n), 1.0);
  // Grade toward the end that lies at the free surface (to 1e-9 of the length), if either does.
  const double tol = 1e-9 * std::max(1.0, wetted.length);
  const bool a_at_surface = std::abs(wetted.a.z()) <= tol, b_at_surface = std::abs(wetted.b.z()) <= tol;
  if (axis.growth > 1 && (a_at_surface != b_at_surface)) {
    for (int k = 1; k < n; ++k) lengths[static_cast<std::size_t>(k)] = lengths[static_cast<std::size_t>(k - 1)] * axis.growth;
    if (b_at_surface) std::reverse(lengths.begin(), lengths.end());
  }
  double total = 0;
  for (double l : lengths) total += l;
  std::vector<double> bounds{0.0};
  double s = 0;
  for (int k = 0; k < n - 1; ++k) {
    s += lengths[static_cast<std::size_t>(k)] / total;
    bounds.push_back(s);
  }
  bounds.push_back(1.0);
  return bounds;
}

int segment_of(const Vec3& point, const WettedAxis& wetted, const std::vector<double>& bounds) {
  const int n = static_cast<int>(bounds.size()) - 1;
  if (n <= 1 || !wetted.wetted()) return 0;
  const Vec3 e = (wetted.b - wetted.a) / wetted.length;
  const double s = (point - wetted.a).dot(e) / wetted.length;
  for (int k = 1; k < n; ++k) {
    if (s < bounds[static_cast<std::size_t>(k)]) return k - 1;
  }
  return n - 1;
}

}  // namespace tethys::hybrid
