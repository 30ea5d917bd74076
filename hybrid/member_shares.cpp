#include "hybrid/member_shares.hpp"

#include "bem/incident_wave.hpp"

#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace tethys::hybrid {

namespace {

using cdouble = std::complex<double>;

/// Where each hull panel goes: (member id, segment).
std::vector<std::pair<int, int>> group_keys(const PanelMesh& hull, const std::vector<MemberAxis>& axes,
                                            double depth) {
  std::map<int, std::pair<WettedAxis, std::vector<double>>> lookup;
  for (const MemberAxis& axis : axes) {
    const WettedAxis w = wetted_part(axis, depth);
    lookup[axis.id] = {w, segment_bounds(axis, w)};
  }
  std::vector<std::pair<int, int>> keys(hull.size());
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const int id = std::max(0, hull.member[i].value);
    const auto found = lookup.find(id);
    const int segment =
        found == lookup.end() ? 0 : segment_of(hull.panels[i].centroid, found->second.first, found->second.second);
    keys[i] = {id, segment};
  }
  return keys;
}

}  // namespace

MemberFrequencyShares lump_by_member(const PanelMesh& mesh, const bem::FrequencyResult& result,
                                     const bem::Environment& environment, const Vec3& reference_point,
                                     const std::vector<double>& heading_deg, const std::vector<MemberAxis>& axes) {
  PanelMesh hull;
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    if (mesh.kind[i] != PanelKind::lid) hull.add(mesh.panels[i], mesh.member[i], mesh.kind[i]);
  }
  const auto n = static_cast<Eigen::Index>(hull.size());
  const std::size_t nh = heading_deg.size();
  if (result.radiation_potential.rows() != n || result.radiation_potential.cols() != 6) {
    throw std::invalid_argument("lump_by_member: the result holds no radiation potentials for the " +
                                std::to_string(n) + " hull panels");
  }
  if (result.diffraction_potential.rows() != n || static_cast<std::size_t>(result.diffraction_potential.cols()) != nh) {
    throw std::invalid_argument("lump_by_member: the result holds no diffraction potentials for the " +
                                std::to_string(nh) + " headings");
  }
  const double rho = environment.rho, omega = result.omega;
  const cdouble iwr(0, omega * rho);
  std::vector<bem::IncidentWave> waves;
  for (const double beta : heading_deg) {
    waves.emplace_back(omega, result.wavenumber, environment.depth, environment.g, beta * std::numbers::pi / 180);
  }

  const std::vector<std::pair<int, int>> keys = group_keys(hull, axes, environment.depth);
  std::map<std::pair<int, int>, std::size_t> index;
  for (const auto& key : keys) index.emplace(key, 0);
  MemberFrequencyShares out;
  out.omega = omega;
  out.wavenumber = result.wavenumber;
  for (auto& [key, slot] : index) {
    slot = out.groups.size();
    MemberShare g;
    g.member = key.first;
    g.segment = key.second;
    g.excitation.assign(nh, Vec6c::Zero());
    out.groups.push_back(std::move(g));
  }
  // Per group: ∫ φ_j n_i dS (radiation, columns 0..5) and the scattered + incident integrals.
  std::vector<Eigen::Matrix<cdouble, 6, 6>> radiation(out.groups.size(), Eigen::Matrix<cdouble, 6, 6>::Zero());
  for (Eigen::Index i = 0; i < n; ++i) {
    const Panel& p = hull.panels[static_cast<std::size_t>(i)];
    MemberShare& g = out.groups[index.at(keys[static_cast<std::size_t>(i)])];
    g.panels += 1;
    g.wetted_area += p.area;
    const Vec3 arm = (p.centroid - reference_point).cross(p.normal);
    Vec6 normal;
    normal << p.normal, arm;
    const Vec6 weighted = p.area * normal;
    auto& rad = radiation[index.at(keys[static_cast<std::size_t>(i)])];
    for (int j = 0; j < 6; ++j) rad.col(j) += weighted.cast<cdouble>() * result.radiation_potential(i, j);
    const std::vector<QuadraturePoint> points = quadrature_points(p, 2);  // the solver's force points
    for (std::size_t b = 0; b < nh; ++b) {
      // Froude–Krylov by the Gauss points with their own moment arms, scattered part at the centroid.
      Vec6c fk = Vec6c::Zero();
      cdouble mean_incident = 0;
      for (const QuadraturePoint& q : points) {
        const cdouble phi = waves[b].potential(q.point) * q.weight;
        mean_incident += phi;
        const Vec3 m = (q.point - reference_point).cross(p.normal);
        fk.head<3>() += phi * p.normal.cast<cdouble>();
        fk.tail<3>() += phi * m.cast<cdouble>();
      }
      const cdouble scattered = result.diffraction_potential(i, static_cast<Eigen::Index>(b)) - mean_incident / p.area;
      g.excitation[b] += iwr * (fk + weighted.cast<cdouble>() * scattered);
    }
  }
  for (std::size_t k = 0; k < out.groups.size(); ++k) {
    out.groups[k].added_mass = -rho * radiation[k].real();
    out.groups[k].radiation_damping = omega * rho * radiation[k].imag();
  }
  // Each group's stretch of axis: its panels' vertex projections, clipped to the wetted part.
  std::map<int, const MemberAxis*> axis_of;
  for (const MemberAxis& axis : axes) axis_of[axis.id] = &axis;
  std::vector<double> lo(out.groups.size(), 1e300), hi(out.groups.size(), -1e300);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto slot = index.at(keys[static_cast<std::size_t>(i)]);
    const auto found = axis_of.find(out.groups[slot].member);
    if (found == axis_of.end()) continue;
    const MemberAxis& axis = *found->second;
    const Vec3 d = axis.end_b - axis.end_a;
    const Panel& p = hull.panels[static_cast<std::size_t>(i)];
    for (int v = 0; v < p.vertex_count; ++v) {
      const double t = (p.vertices[static_cast<std::size_t>(v)] - axis.end_a).dot(d) / d.squaredNorm();
      lo[slot] = std::min(lo[slot], t);
      hi[slot] = std::max(hi[slot], t);
    }
  }
  for (std::size_t k = 0; k < out.groups.size(); ++k) {
    const auto found = axis_of.find(out.groups[k].member);
    if (found == axis_of.end()) continue;
    const MemberAxis& axis = *found->second;
    const WettedAxis wet = wetted_part(axis, environment.depth);
    const double t0 = std::max(lo[k], wet.t_a), t1 = std::min(hi[k], wet.t_b);
    if (!wet.wetted() || !(t1 > t0)) continue;
    MemberShare& g = out.groups[k];
    g.has_axis = true;
    g.t_a = t0;
    g.t_b = t1;
    g.axis_a = axis.end_a + t0 * (axis.end_b - axis.end_a);
    g.axis_b = axis.end_a + t1 * (axis.end_b - axis.end_a);
  }
  return out;
}

void MemberShare::add(const MemberShare& other) {
  if (excitation.empty()) excitation.assign(other.excitation.size(), Vec6c::Zero());
  panels += other.panels;
  wetted_area += other.wetted_area;
  added_mass += other.added_mass;
  radiation_damping += other.radiation_damping;
  for (std::size_t b = 0; b < other.excitation.size(); ++b) excitation[b] += other.excitation[b];
  if (other.has_axis) {
    if (!has_axis || other.t_a < t_a) { t_a = other.t_a; axis_a = other.axis_a; }
    if (!has_axis || other.t_b > t_b) { t_b = other.t_b; axis_b = other.axis_b; }
    has_axis = true;
  }
}

MemberFrequencyShares per_member(const MemberFrequencyShares& shares) {
  MemberFrequencyShares out;
  out.omega = shares.omega;
  out.wavenumber = shares.wavenumber;
  for (const MemberShare& g : shares.groups) {
    if (out.groups.empty() || out.groups.back().member != g.member) {
      MemberShare m = g;
      m.segment = 0;
      out.groups.push_back(std::move(m));
      continue;
    }
    out.groups.back().add(g);
  }
  return out;
}

MemberShare body_total(const MemberFrequencyShares& shares) {
  MemberShare total;
  total.member = -1;
  for (const MemberShare& g : shares.groups) total.add(g);
  return total;
}

}  // namespace tethys::hybrid
