// The hybrid step's coefficients in NAME.nc: member and segment shares of A, B, X, the Morison
// form in member axes and the moment corrections — the numbers of members_A/B/X.csv,
// members_morison.csv and moment_corrections.csv (io/member_writers.cpp) on a `member` × `segment`
// grid. Layout in netcdf_writer.hpp and docs/file_formats.md.
#include "io/netcdf_file.hpp"
#include "io/netcdf_writer.hpp"

#include "hybrid/member_shares.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tethys::io::netcdf {
namespace {

std::string omega_text(double omega) { return "omega = " + std::to_string(omega); }

/// The `member` coordinate (ids ascending, as in the CSVs) and the longest segment count.
struct MemberGrid {
  std::vector<int> ids;
  std::size_t segments{1};
  [[nodiscard]] std::size_t member(int id) const {
    return static_cast<std::size_t>(std::lower_bound(ids.begin(), ids.end(), id) - ids.begin());
  }
};

MemberGrid member_grid(const NetCdfMembers& members) {
  MemberGrid grid;
  const auto add = [&](int id, int segment, double omega) {
    if (segment < 0) {
      throw std::invalid_argument("write_netcdf: member " + std::to_string(id) + " has segment " +
                                  std::to_string(segment) + " at " + omega_text(omega));
    }
    grid.ids.push_back(id);
    grid.segments = std::max(grid.segments, static_cast<std::size_t>(segment) + 1);
  };
  for (const NetCdfMembers::Frequency& f : members.frequencies) {
    for (const hybrid::MemberShare& g : f.shares.groups) add(g.member, g.segment, f.shares.omega);
    for (const hybrid::MorisonForm& m : f.forms) add(m.member, m.segment, f.shares.omega);
    for (const hybrid::MomentCorrection& c : f.corrections) add(c.member, c.segment, f.shares.omega);
  }
  std::sort(grid.ids.begin(), grid.ids.end());
  grid.ids.erase(std::unique(grid.ids.begin(), grid.ids.end()), grid.ids.end());
  return grid;
}

/// For each ω row, the member frequency solved at that ω (to 1e-9 relative), or null.
std::vector<const NetCdfMembers::Frequency*> match_rows(const DatasetFrame& frame, const NetCdfMembers& members) {
  std::vector<const NetCdfMembers::Frequency*> at_row(frame.rows.size(), nullptr);
  for (const NetCdfMembers::Frequency& f : members.frequencies) {
    const double w = f.shares.omega;
    std::size_t found = frame.rows.size();
    for (std::size_t k = 0; k < frame.rows.size(); ++k) {
      if (frame.rows[k] && std::abs(frame.rows[k]->omega - w) <= 1e-9 * std::abs(w)) found = k;
    }
    if (found == frame.rows.size()) {
      throw std::invalid_argument("write_netcdf: member coefficients at " + omega_text(w) +
                                  ", a frequency the database does not have");
    }
    if (at_row[found]) throw std::invalid_argument("write_netcdf: member coefficients at " + omega_text(w) + " twice");
    at_row[found] = &f;
  }
  return at_row;
}

template <class Sizes>
void check_headings(const Sizes& sizes, std::size_t headings, int member, double omega, const char* what) {
  for (const std::size_t size : sizes) {
    if (size != headings) {
      throw std::invalid_argument("write_netcdf: member " + std::to_string(member) + ": " + std::to_string(size) + " " +
                                  what + " for " + std::to_string(headings) + " headings at " + omega_text(omega));
    }
  }
}

}  // namespace

void write_member_variables(NcFile& nc, const DatasetFrame& frame, const NetCdfMembers& members) {
  const MemberGrid grid = member_grid(members);
  if (grid.ids.empty()) return;
  const std::vector<const NetCdfMembers::Frequency*> at_row = match_rows(frame, members);
  const std::size_t n = frame.rows.size(), nm = grid.ids.size(), ns = grid.segments, nh = frame.headings;
  const auto slot = [&](int member, int segment) {  // index of (member, segment) on the grid
    return grid.member(member) * ns + static_cast<std::size_t>(segment);
  };

  // Coordinates: member id (index), name and kind; segment index; the member axes e1, e2, e3.
  const int d_member = nc.dimension("member", nm);
  const int d_segment = nc.dimension("segment", ns);
  const int d_axis = nc.dimension("member_axis", 3);
  std::vector<std::string> names, kinds;
  std::vector<double> frames(nm * 9, nan);
  for (std::size_t m = 0; m < nm; ++m) {
    const hybrid::MemberAxis* axis = hybrid::find_axis(members.axes, grid.ids[m]);
    names.push_back(axis ? axis->name : grid.ids[m] == 0 ? "hull" : "member " + std::to_string(grid.ids[m]));
    kinds.emplace_back(axis && axis->morison_only ? "morison" : "panels");
    if (!axis) continue;
    for (int c = 0; c < 3; ++c) {
      for (int a = 0; a < 3; ++a) frames[m * 9 + static_cast<std::size_t>(c * 3 + a)] = axis->frame(c, a);
    }
  }
  int v = nc.ints("member", {d_member}, grid.ids);
  nc.attribute(v, "long_name", "Member id of the model (0: panels of no member)");
  v = nc.strings("member_name", {d_member}, names);
  nc.attribute(v, "long_name", "Member name");
  v = nc.strings("member_kind", {d_member}, kinds);
  nc.attribute(v, "long_name",
               "panels: share of the BEM body totals; morison: Morison-only member (not in the BEM totals)");
  std::vector<int> segments(ns);
  for (std::size_t s = 0; s < ns; ++s) segments[s] = static_cast<int>(s);
  v = nc.ints("segment", {d_segment}, segments);
  nc.attribute(v, "long_name", "Segment along the member's wetted axis, 0-based");
  v = nc.strings("member_axis", {d_axis}, {"e1", "e2", "e3"});
  nc.attribute(v, "long_name", "Member axes: e1 along the axis (joint a to b), e2 and e3 the section axes");
  const std::string member_coords = " member_name member_kind";
  const std::string omega_coords = frame.frequency_coords + member_coords;
  v = nc.doubles("member_frame", {d_member, frame.space_coordinate, d_axis}, frames);
  nc.attribute(v, "long_name", "Member axes e1, e2, e3 in global coordinates (columns)");
  nc.attribute(v, "coordinates", member_coords.substr(1));

  // Shares: per member as members_A/B/X.csv (segments summed), and per segment.
  std::vector<double> a_m(n * nm * 36, nan), b_m(a_m), a_s(n * nm * ns * 36, nan), b_s(a_s);
  SplitComplex x_m(n * nh * nm * 6, frame.conjugate), x_s(n * nh * nm * ns * 6, frame.conjugate);
  // Morison form and moment corrections per segment.
  std::vector<double> ca(n * nm * ns * 3, nan), a_per_length(ca), b_per_length(ca);
  SplitComplex cm(n * nh * nm * ns * 3, frame.conjugate), f_per_length(cm);
  std::vector<double> ma(n * nm * ns * 18, nan), mb(ma);
  SplitComplex mx(n * nh * nm * ns * 3, frame.conjugate);
  std::vector<double> start(nm * ns * 3, nan), end(start), point(start), length(nm * ns, nan), volume(length);
  const auto put_matrix = [](std::vector<double>& to, std::size_t at, const bem::Mat6& from) {
    for (int j = 0; j < 6; ++j) {  // [radiating_dof = j][influenced_dof = i] = M(i, j), as added_mass
      for (int i = 0; i < 6; ++i) to[at * 36 + static_cast<std::size_t>(j * 6 + i)] = from(i, j);
    }
  };
  const auto put_vector = [](std::vector<double>& to, std::size_t at, const Vec3& from) {
    for (int c = 0; c < 3; ++c) to[at * 3 + static_cast<std::size_t>(c)] = from(c);
  };
  for (std::size_t k = 0; k < n; ++k) {
    const NetCdfMembers::Frequency* f = at_row[k];
    if (!f) continue;
    const double w = f->shares.omega;
    std::map<std::pair<int, int>, int> seen;
    for (const hybrid::MemberShare& g : f->shares.groups) {
      if (seen[{g.member, g.segment}]++) {
        throw std::invalid_argument("write_netcdf: member " + std::to_string(g.member) + " segment " +
                                    std::to_string(g.segment) + " twice at " + omega_text(w));
      }
      check_headings(std::vector<std::size_t>{g.excitation.size()}, nh, g.member, w, "excitation vectors");
      const std::size_t at = k * nm * ns + slot(g.member, g.segment);
      put_matrix(a_s, at, g.added_mass);
      put_matrix(b_s, at, g.radiation_damping);
      for (std::size_t h = 0; h < nh; ++h) {
        for (std::size_t i = 0; i < 6; ++i) {
          x_s.set(((k * nh + h) * nm * ns + slot(g.member, g.segment)) * 6 + i,
                  g.excitation[h](static_cast<Eigen::Index>(i)));
        }
      }
    }
    // The member sums exactly as members_A/B/X.csv get them (hybrid::per_member, in group order).
    hybrid::MemberFrequencyShares sorted = f->shares;
    std::stable_sort(sorted.groups.begin(), sorted.groups.end(),
                     [](const hybrid::MemberShare& p, const hybrid::MemberShare& q) {
                       return p.member != q.member ? p.member < q.member : p.segment < q.segment;
                     });
    for (const hybrid::MemberShare& m : hybrid::per_member(sorted).groups) {
      const std::size_t at = k * nm + grid.member(m.member);
      put_matrix(a_m, at, m.added_mass);
      put_matrix(b_m, at, m.radiation_damping);
      for (std::size_t h = 0; h < nh; ++h) {
        for (std::size_t i = 0; i < 6; ++i) {
          x_m.set(((k * nh + h) * nm + grid.member(m.member)) * 6 + i, m.excitation[h](static_cast<Eigen::Index>(i)));
        }
      }
    }
    for (const hybrid::MorisonForm& form : f->forms) {
      check_headings(std::vector<std::size_t>{form.cm.size(), form.force_per_length.size()}, nh, form.member, w,
                     "Cm vectors");
      const std::size_t s = slot(form.member, form.segment), at = k * nm * ns + s;
      for (std::size_t a = 0; a < 3; ++a) {
        const auto e = static_cast<Eigen::Index>(a);
        ca[at * 3 + a] = form.ca(e);
        a_per_length[at * 3 + a] = form.added_mass_per_length(e, e);
        b_per_length[at * 3 + a] = form.damping_per_length(e, e);
        for (std::size_t h = 0; h < nh; ++h) {
          const std::size_t ah = ((k * nh + h) * nm * ns + s) * 3 + a;
          cm.set(ah, form.cm[h](e));
          f_per_length.set(ah, form.force_per_length[h](e));
        }
      }
      if (std::isnan(length[s])) {  // the segment's geometry: the same at every frequency
        put_vector(start, s, form.a);
        put_vector(end, s, form.b);
        length[s] = form.length;
        volume[s] = form.displaced_volume;
      }
    }
    for (const hybrid::MomentCorrection& c : f->corrections) {
      check_headings(std::vector<std::size_t>{c.excitation.size()}, nh, c.member, w, "excitation corrections");
      const std::size_t s = slot(c.member, c.segment), at = k * nm * ns + s;
      for (std::size_t j = 0; j < 6; ++j) {  // [radiating_dof = j][space_coordinate = c]
        for (std::size_t r = 0; r < 3; ++r) {
          const auto jj = static_cast<Eigen::Index>(j), rr = static_cast<Eigen::Index>(r);
          ma[at * 18 + j * 3 + r] = c.added_mass(rr, jj);
          mb[at * 18 + j * 3 + r] = c.radiation_damping(rr, jj);
        }
      }
      for (std::size_t h = 0; h < nh; ++h) {
        for (std::size_t r = 0; r < 3; ++r) {
          mx.set(((k * nh + h) * nm * ns + s) * 3 + r, c.excitation[h](static_cast<Eigen::Index>(r)));
        }
      }
      if (std::isnan(point[s * 3])) put_vector(point, s, c.point);
    }
  }

  const auto described = [&](int var, const char* long_name, const char* description, const std::string& coords) {
    nc.attribute(var, "long_name", long_name);
    nc.attribute(var, "description", description);
    nc.attribute(var, "coordinates", coords);
  };
  const int d_omega = frame.omega, d_rad = frame.radiating_dof, d_inf = frame.influenced_dof;
  const int d_complex = frame.complex, d_dir = frame.wave_direction, d_space = frame.space_coordinate;
  described(nc.doubles("member_added_mass", {d_omega, d_member, d_rad, d_inf}, a_m), "Member added mass",
            "member's share of added_mass (members_A.csv) [kg, kg m, kg m^2]", omega_coords);
  described(nc.doubles("member_radiation_damping", {d_omega, d_member, d_rad, d_inf}, b_m), "Member radiation damping",
            "member's share of radiation_damping (members_B.csv) [kg/s, kg m/s, kg m^2/s]", omega_coords);
  described(nc.doubles("segment_added_mass", {d_omega, d_member, d_segment, d_rad, d_inf}, a_s), "Segment added mass",
            "member segment's share of added_mass [kg, kg m, kg m^2]", omega_coords);
  described(nc.doubles("segment_radiation_damping", {d_omega, d_member, d_segment, d_rad, d_inf}, b_s),
            "Segment radiation damping", "member segment's share of radiation_damping [kg/s, kg m/s, kg m^2/s]",
            omega_coords);
  const std::vector<int> per_axis{d_omega, d_member, d_segment, d_axis};
  described(nc.doubles("morison_ca", per_axis, ca), "Morison added-mass coefficient Ca",
            "added_mass_per_length / (rho A) along e1, e2, e3 (members_morison.csv ca_k) [-]", omega_coords);
  described(nc.doubles("morison_added_mass_per_length", per_axis, a_per_length), "Added mass per unit length",
            "diagonal of the translational block in member axes over the segment length [kg/m]", omega_coords);
  described(nc.doubles("morison_damping_per_length", per_axis, b_per_length), "Radiation damping per unit length",
            "diagonal of the translational block in member axes over the segment length [kg/(m s)]", omega_coords);
  described(nc.doubles("moment_correction_added_mass", {d_omega, d_member, d_segment, d_rad, d_space}, ma),
            "Moment correction of the added mass",
            "moment about x, y, z that the segment's force at moment_correction_point does not carry, per unit "
            "acceleration of radiating_dof [kg m, kg m^2]",
            omega_coords);
  described(nc.doubles("moment_correction_radiation_damping", {d_omega, d_member, d_segment, d_rad, d_space}, mb),
            "Moment correction of the radiation damping",
            "as moment_correction_added_mass, per unit velocity [kg m/s, kg m^2/s]", omega_coords);
  if (nh > 0) {
    described(nc.doubles("member_excitation_force", {d_complex, d_omega, d_dir, d_member, d_inf}, x_m.values()),
              "Member excitation force",
              "member's share of excitation_force (members_X.csv) per unit wave amplitude [N/m, N m/m]", omega_coords);
    described(
        nc.doubles("segment_excitation_force", {d_complex, d_omega, d_dir, d_member, d_segment, d_inf}, x_s.values()),
        "Segment excitation force", "member segment's share of excitation_force [N/m, N m/m]", omega_coords);
    const std::vector<int> per_heading{d_complex, d_omega, d_dir, d_member, d_segment, d_axis};
    described(nc.doubles("morison_cm", per_heading, cm.values()), "Morison inertia coefficient Cm",
              "segment's wave force along e_k over rho V times the undisturbed acceleration along e_k at its axis; "
              "NaN where there is none [-]",
              omega_coords);
    described(nc.doubles("morison_force_per_length", per_heading, f_per_length.values()), "Wave force per unit length",
              "segment's wave force in member axes over its length, per unit wave amplitude [N/m per m]", omega_coords);
    described(nc.doubles("moment_correction_excitation", {d_complex, d_omega, d_dir, d_member, d_segment, d_space},
                         mx.values()),
              "Moment correction of the excitation",
              "moment about x, y, z that the segment's force at moment_correction_point does not carry [N m/m]",
              omega_coords);
  }
  described(nc.doubles("segment_axis_start", {d_member, d_segment, d_space}, start), "Segment axis start",
            "start of the segment's stretch of wetted member axis (members_morison.csv xa, ya, za) [m]",
            member_coords.substr(1));
  described(nc.doubles("segment_axis_end", {d_member, d_segment, d_space}, end), "Segment axis end",
            "end of the segment's stretch of wetted member axis (xb, yb, zb) [m]", member_coords.substr(1));
  described(nc.doubles("segment_length", {d_member, d_segment}, length), "Segment length", "[m]",
            member_coords.substr(1));
  described(nc.doubles("segment_displaced_volume", {d_member, d_segment}, volume), "Segment displaced volume",
            "integral of the section area along the segment [m^3]", member_coords.substr(1));
  described(nc.doubles("moment_correction_point", {d_member, d_segment, d_space}, point), "Moment correction point",
            "where the segment's force is placed: its axis mid-point, or the reference point for a group without "
            "an axis [m]",
            member_coords.substr(1));
}

}  // namespace tethys::io::netcdf
