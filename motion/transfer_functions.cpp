// Transfer functions from the RAOs (see transfer_functions.hpp).
#include "motion/transfer_functions.hpp"

#include "motion/morison.hpp"

#include <cmath>
#include <numbers>

namespace tethys::motion {

Vec3c point_motion(const Vec6c& xi, const Vec3& arm) {
  const Vec3c t = xi.head<3>(), r = xi.tail<3>();
  return t + r.cross(arm.cast<std::complex<double>>());
}

Vec3c point_velocity(const Vec6c& xi, const Vec3& arm, double omega) {
  return std::complex<double>(0, omega) * point_motion(xi, arm);
}

Vec3c point_acceleration(const Vec6c& xi, const Vec3& arm, double omega) {
  return -omega * omega * point_motion(xi, arm);
}

std::complex<double> relative_vertical_motion(const Vec6c& xi, const Vec3& point, const Vec3& origin, double omega,
                                              double heading_deg, const bem::Environment& env) {
  const double k = wavenumber(omega, env), b = heading_deg * std::numbers::pi / 180;
  const std::complex<double> eta = std::polar(1.0, -k * (point.x() * std::cos(b) + point.y() * std::sin(b)));
  return eta - point_motion(xi, point - origin)(2);
}

ResponseTable transfer_functions(const RaoResult& raos, const Vec3& origin, const std::vector<ResponsePoint>& points,
                                 const std::vector<ResponsePoint>& deck_points, const std::vector<Tether>& tethers,
                                 const std::vector<TetherState>& states, const Pose& pose, const Vec3& ref,
                                 const bem::Environment& env) {
  ResponseTable t;
  t.omega = raos.omega;
  for (int d = 0; d < 6; ++d) {
    t.response.push_back(mode_names[d]);
    t.unit.push_back(d < 3 ? "m/m" : "rad/m");
  }
  const char* axes[3] = {"x", "y", "z"};
  for (const ResponsePoint& p : points) {
    for (const char* kind : {"motion", "velocity", "acceleration"}) {
      for (const char* a : axes) {
        t.response.push_back(p.name + ":" + kind + "_" + a);
        t.unit.push_back(kind[0] == 'm' ? "m/m" : kind[0] == 'v' ? "m/s/m" : "m/s2/m");
      }
    }
  }
  for (const ResponsePoint& p : deck_points) {
    t.response.push_back(p.name + ":relative_vertical_motion");
    t.unit.push_back("m/m");
  }
  std::vector<Eigen::Matrix<double, 1, 6>> sensitivity;
  for (std::size_t n = 0; n < tethers.size(); ++n) {
    t.response.push_back((tethers[n].name.empty() ? "tether" + std::to_string(n + 1) : tethers[n].name) + ":tension");
    t.unit.push_back("N/m");
    sensitivity.push_back(tension_sensitivity(states[n], pose, ref));
  }
  for (const HeadingRao& h : raos.headings) {
    t.heading_deg.push_back(h.heading_deg);
    auto& per_heading = t.value.emplace_back();
    for (std::size_t k = 0; k < raos.omega.size(); ++k) {
      const double w = raos.omega[k];
      const Vec6c& xi = h.rao[k];
      std::vector<std::complex<double>>& row = per_heading.emplace_back();
      row.reserve(t.response.size());
      for (int d = 0; d < 6; ++d) row.push_back(xi(d));
      for (const ResponsePoint& p : points) {
        const Vec3 arm = p.point - origin;
        for (const Vec3c& v : {point_motion(xi, arm), point_velocity(xi, arm, w), point_acceleration(xi, arm, w)}) {
          for (int a = 0; a < 3; ++a) row.push_back(v(a));
        }
      }
      for (const ResponsePoint& p : deck_points) {
        row.push_back(relative_vertical_motion(xi, p.point, origin, w, h.heading_deg, env));
      }
      for (const auto& s : sensitivity) row.push_back((s.cast<std::complex<double>>() * xi)(0));
    }
  }
  return t;
}

}  // namespace tethys::motion
