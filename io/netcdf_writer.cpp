// Capytaine-style NetCDF-4 dataset of a HydroDatabase; the layout is documented in netcdf_writer.hpp
// and docs/file_formats.md. Uses the netCDF C API (Debian's libnetcdf).
#include "io/netcdf_writer.hpp"

#include "io/netcdf_file.hpp"
#include "mesher/errors.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace tethys::io {
namespace {

namespace fs = std::filesystem;
using netcdf::nan;
using netcdf::NcFile;

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr const char* dof_names[6] = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};

/// One ω of the dataset: a solved frequency, or an added-mass limit (ω = 0 or ∞) of the database.
struct Row {
  double omega;
  const bem::FrequencyResult* result;  ///< null for a limit row
  const bem::Mat6* limit_added_mass;   ///< null for a solved row
};

double period_of(double omega) { return omega == 0 ? inf : std::isinf(omega) ? 0.0 : 2 * std::numbers::pi / omega; }

/// A complex per-heading quantity of a result: null when it was not computed (empty vector).
using ComplexField = std::function<std::optional<bem::Vec6c>(const bem::FrequencyResult&, std::size_t heading)>;

std::optional<bem::Vec6c> at(const std::vector<bem::Vec6c>& v, std::size_t h) {
  if (v.empty()) return std::nullopt;
  return v[h];
}

/// Mean drift [motion_condition = fixed, free][ω][heading][influenced_dof], real, per unit wave
/// amplitude squared; NaN where not computed (limit rows, a condition not solved) and, for the far
/// field, in heave, roll and pitch, which the momentum relations (Maruo 1960, Newman 1967) do not
/// give. Left out when no frequency has it.
void write_drift(NcFile& nc, const netcdf::DatasetFrame& frame, const char* name, const char* long_name,
                 const char* description, bem::FrequencyResult::MeanDriftSet bem::FrequencyResult::*drift,
                 bool far_field, int& d_condition) {
  const std::size_t n = frame.rows.size(), nh = frame.headings;
  if (nh == 0) return;
  std::vector<double> values(2 * n * nh * 6, nan);
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (!frame.rows[k]) continue;
    const bem::FrequencyResult::MeanDriftSet& set = frame.rows[k]->*drift;
    for (std::size_t condition = 0; condition < 2; ++condition) {
      const std::vector<bem::Vec6>& by_heading = condition == 0 ? set.fixed : set.floating;
      if (by_heading.empty()) continue;
      any = true;
      for (std::size_t h = 0; h < nh; ++h) {
        for (std::size_t i = 0; i < 6; ++i) {
          if (far_field && i >= 2 && i <= 4) continue;
          values[((condition * n + k) * nh + h) * 6 + i] = by_heading[h](static_cast<Eigen::Index>(i));
        }
      }
    }
  }
  if (!any) return;
  if (d_condition < 0) {
    d_condition = nc.dimension("motion_condition", 2);
    const int var = nc.strings("motion_condition", {d_condition}, {"fixed", "free"});
    nc.attribute(var, "long_name", "Body held fixed, or freely floating with its RAOs");
  }
  const int var = nc.doubles(name, {d_condition, frame.omega, frame.wave_direction, frame.influenced_dof}, values);
  nc.attribute(var, "long_name", long_name);
  nc.attribute(var, "description", description);
  nc.attribute(var, "units", "N/m^2 (Surge, Sway, Heave), N m/m^2 (Roll, Pitch, Yaw)");
  nc.attribute(var, "coordinates", frame.frequency_coords);
}

}  // namespace

void write_netcdf(const fs::path& file, const bem::HydroDatabase& db, const NetCdfOptions& options,
                  const NetCdfMembers* members) {
  const std::size_t n_headings = db.heading_deg.size();

  std::vector<Row> rows;
  for (const bem::FrequencyResult& r : db.frequencies) {
    if (!(r.omega >= 0)) throw std::invalid_argument("write_netcdf: omega must be >= 0");
    for (const std::vector<bem::Vec6c>* v : {&r.excitation_diffraction, &r.excitation_haskind, &r.froude_krylov}) {
      if (!v->empty() && v->size() != n_headings) {
        throw std::invalid_argument("write_netcdf: " + std::to_string(v->size()) + " excitation vectors for " +
                                    std::to_string(n_headings) + " headings at omega = " + std::to_string(r.omega));
      }
    }
    for (const std::vector<bem::Vec6>* v : {&r.drift_momentum.fixed, &r.drift_momentum.floating,
                                            &r.drift_pressure.fixed, &r.drift_pressure.floating}) {
      if (!v->empty() && v->size() != n_headings) {
        throw std::invalid_argument("write_netcdf: " + std::to_string(v->size()) + " mean drift vectors for " +
                                    std::to_string(n_headings) + " headings at omega = " + std::to_string(r.omega));
      }
    }
    rows.push_back({r.omega, &r, nullptr});
  }
  if (db.added_mass_zero_frequency) rows.push_back({0.0, nullptr, &*db.added_mass_zero_frequency});
  if (db.added_mass_infinite_frequency) rows.push_back({inf, nullptr, &*db.added_mass_infinite_frequency});
  // Capytaine's datasets are sorted by ω (pandas index → xarray); .sel and interpolation expect it.
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.omega < b.omega; });
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].omega == rows[k - 1].omega) {
      throw std::invalid_argument("write_netcdf: omega = " + std::to_string(rows[k].omega) + " appears twice");
    }
  }
  const std::size_t n = rows.size();

  fs::path tmp = file;
  tmp += ".tmp";
  try {
    NcFile nc(tmp);
    const int d_omega = nc.dimension("omega", n);
    const int d_rad = nc.dimension("radiating_dof", 6);
    const int d_inf = nc.dimension("influenced_dof", 6);
    const int d_complex = nc.dimension("complex", 2);
    const int d_space = nc.dimension("space_coordinate", 3);
    // NetCDF treats a length of 0 as "unlimited": no headings, no wave_direction dimension.
    const int d_dir = n_headings > 0 ? nc.dimension("wave_direction", n_headings) : -1;

    // Coordinates.
    std::vector<double> omega, period, wavenumber, wavelength;
    for (const Row& row : rows) {
      omega.push_back(row.omega);
      period.push_back(period_of(row.omega));
      const double k = row.result ? row.result->wavenumber : row.omega == 0 ? 0.0 : inf;
      wavenumber.push_back(k);
      wavelength.push_back(k == 0 ? inf : std::isinf(k) ? 0.0 : 2 * std::numbers::pi / k);
    }
    int v = nc.doubles("omega", {d_omega}, omega, false);
    nc.attribute(v, "long_name", "Angular frequency");
    nc.attribute(v, "units", "rad/s");
    v = nc.doubles("period", {d_omega}, period);
    nc.attribute(v, "long_name", "Period");
    nc.attribute(v, "units", "s");
    v = nc.doubles("wavenumber", {d_omega}, wavenumber);
    nc.attribute(v, "long_name", "Angular wavenumber");
    nc.attribute(v, "units", "rad/m");
    v = nc.doubles("wavelength", {d_omega}, wavelength);
    nc.attribute(v, "long_name", "Wave length");
    nc.attribute(v, "units", "m");
    if (n_headings > 0) {
      std::vector<double> direction;
      for (double deg : db.heading_deg) direction.push_back(deg * std::numbers::pi / 180.0);
      v = nc.doubles("wave_direction", {d_dir}, direction, false);
      nc.attribute(v, "long_name", "Wave direction");
      nc.attribute(v, "units", "rad");
    }
    const std::vector<std::string> dofs(std::begin(dof_names), std::end(dof_names));
    v = nc.strings("radiating_dof", {d_rad}, dofs);
    nc.attribute(v, "long_name", "Radiating DOF");
    v = nc.strings("influenced_dof", {d_inf}, dofs);
    nc.attribute(v, "long_name", "Influenced DOF");
    nc.strings("complex", {d_complex}, {"re", "im"});
    nc.strings("space_coordinate", {d_space}, {"x", "y", "z"});
    v = nc.doubles("rho", {}, {db.environment.rho});
    nc.attribute(v, "long_name", "Fluid density");
    nc.attribute(v, "units", "kg/m^3");
    v = nc.doubles("g", {}, {db.environment.g});
    nc.attribute(v, "long_name", "Gravity acceleration");
    nc.attribute(v, "units", "m/s^2");
    v = nc.doubles("water_depth", {}, {db.environment.depth});
    nc.attribute(v, "long_name", "Water depth");
    nc.attribute(v, "units", "m");
    nc.strings("body_name", {}, {db.name});
    v = nc.doubles("rotation_center", {d_space},
                   {db.reference_point.x(), db.reference_point.y(), db.reference_point.z()});
    nc.attribute(v, "long_name", "Reference point of rotations and moments");
    nc.attribute(v, "units", "m");
    // xarray makes the variables named here coordinates when it opens the file (CF convention).
    const std::string frequency_coords = "period wavenumber wavelength rho g water_depth body_name rotation_center";
    const std::string scalar_coords = "rho g water_depth body_name rotation_center";

    // Radiation: added_mass[k][radiating_dof = j][influenced_dof = i] = A(i, j) (header).
    std::vector<double> a(n * 36), b(n * 36);
    for (std::size_t k = 0; k < n; ++k) {
      const bem::Mat6& am = rows[k].result ? rows[k].result->added_mass : *rows[k].limit_added_mass;
      for (int j = 0; j < 6; ++j) {
        for (int i = 0; i < 6; ++i) {
          const std::size_t at = k * 36 + static_cast<std::size_t>(j) * 6 + static_cast<std::size_t>(i);
          a[at] = am(i, j);
          b[at] = rows[k].result ? rows[k].result->radiation_damping(i, j) : 0.0;  // B(0) = B(∞) = 0
        }
      }
    }
    v = nc.doubles("added_mass", {d_omega, d_rad, d_inf}, a);
    nc.attribute(v, "long_name", "Added mass");
    nc.attribute(v, "description", "force on influenced_dof per unit acceleration of radiating_dof [kg, kg m, kg m^2]");
    nc.attribute(v, "coordinates", frequency_coords);
    v = nc.doubles("radiation_damping", {d_omega, d_rad, d_inf}, b);
    nc.attribute(v, "long_name", "Radiation damping");
    nc.attribute(v, "description", "force on influenced_dof per unit velocity of radiating_dof [kg/s, kg m/s, kg m^2/s]");
    nc.attribute(v, "coordinates", frequency_coords);

    // Excitation: [complex][k][h][i], NaN where not computed; left out when nothing was.
    const auto write_complex = [&](const char* name, const char* long_name, const ComplexField& field) {
      if (n_headings == 0) return;
      std::vector<double> values(2 * n * n_headings * 6, nan);
      bool any = false;
      for (std::size_t k = 0; k < n; ++k) {
        if (!rows[k].result) continue;
        for (std::size_t h = 0; h < n_headings; ++h) {
          const std::optional<bem::Vec6c> x = field(*rows[k].result, h);
          if (!x) continue;
          any = true;
          for (std::size_t i = 0; i < 6; ++i) {
            std::complex<double> z = (*x)(static_cast<Eigen::Index>(i));
            if (options.capytaine_time_convention) z = std::conj(z);
            const std::size_t at = (k * n_headings + h) * 6 + i;
            values[at] = z.real();
            values[n * n_headings * 6 + at] = z.imag();
          }
        }
      }
      if (!any) return;
      const int var = nc.doubles(name, {d_complex, d_omega, d_dir, d_inf}, values);
      nc.attribute(var, "long_name", long_name);
      nc.attribute(var, "description", "per unit wave amplitude [N/m, N m/m]");
      nc.attribute(var, "coordinates", frequency_coords);
    };
    write_complex("excitation_force", "Excitation force",
                  [](const bem::FrequencyResult& r, std::size_t h) { return at(r.excitation_diffraction, h); });
    write_complex("Froude_Krylov_force", "Froude Krylov force",
                  [](const bem::FrequencyResult& r, std::size_t h) { return at(r.froude_krylov, h); });
    write_complex("diffraction_force", "Diffraction force",
                  [](const bem::FrequencyResult& r, std::size_t h) -> std::optional<bem::Vec6c> {
                    if (r.excitation_diffraction.empty() || r.froude_krylov.empty()) return std::nullopt;
                    return bem::Vec6c(r.excitation_diffraction[h] - r.froude_krylov[h]);
                  });
    write_complex("excitation_force_haskind", "Excitation force from the Haskind relation",
                  [](const bem::FrequencyResult& r, std::size_t h) { return at(r.excitation_haskind, h); });

    // Hydrostatics: hydrostatic_stiffness[influenced_dof = i][radiating_dof = j] = C(i, j).
    std::vector<double> c(36);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) c[static_cast<std::size_t>(i * 6 + j)] = db.hydrostatics.stiffness(i, j);
    }
    v = nc.doubles("hydrostatic_stiffness", {d_inf, d_rad}, c);
    nc.attribute(v, "long_name", "Hydrostatic stiffness");
    nc.attribute(v, "description", "buoyancy and waterplane restoring, no body-mass terms [N/m, N, N m]");
    nc.attribute(v, "coordinates", scalar_coords);
    if (db.hydrostatics.volume > 0) {
      v = nc.doubles("displaced_volume", {}, {db.hydrostatics.volume});
      nc.attribute(v, "long_name", "Displaced volume");
      nc.attribute(v, "units", "m^3");
      const Vec3& cb = db.hydrostatics.centre_of_buoyancy;
      v = nc.doubles("center_of_buoyancy", {d_space}, {cb.x(), cb.y(), cb.z()});
      nc.attribute(v, "long_name", "Center of buoyancy");
      nc.attribute(v, "units", "m");
    }

    netcdf::DatasetFrame frame;
    for (const Row& row : rows) frame.rows.push_back(row.result);
    frame.headings = n_headings;
    frame.omega = d_omega;
    frame.wave_direction = d_dir;
    frame.radiating_dof = d_rad;
    frame.influenced_dof = d_inf;
    frame.complex = d_complex;
    frame.space_coordinate = d_space;
    frame.conjugate = options.capytaine_time_convention;
    frame.frequency_coords = frequency_coords;

    // Mean drift, far field (WAMIT's NAME.8) and near field (NAME.9).
    int d_condition = -1;
    write_drift(nc, frame, "drift_force_far_field", "Mean drift force, far field (momentum)",
                "Maruo-Newman momentum conservation; heave, roll and pitch are not given (NaN) [N/m^2, N m/m^2]",
                &bem::FrequencyResult::drift_momentum, true, d_condition);
    write_drift(nc, frame, "drift_force_near_field", "Mean drift force, near field (pressure integration)",
                "Pinkster's direct pressure integration, all six components [N/m^2, N m/m^2]",
                &bem::FrequencyResult::drift_pressure, false, d_condition);

    if (members) netcdf::write_member_variables(nc, frame, *members);

    // Global attributes.
    nc.attribute(NC_GLOBAL, "title", "Tethys BEM results: " + db.name);
    nc.attribute(NC_GLOBAL, "source", "Tethys 0.1");
    nc.attribute(NC_GLOBAL, "body_name", db.name);
    nc.attribute(NC_GLOBAL, "rho", db.environment.rho);
    nc.attribute(NC_GLOBAL, "g", db.environment.g);
    nc.attribute(NC_GLOBAL, "water_depth", db.environment.depth);
    nc.attribute(NC_GLOBAL, "time_convention",
                 options.capytaine_time_convention
                     ? "x(t) = Re(X exp(-i omega t)) as Capytaine: complex values are the conjugates of the "
                       "e^{+i omega t} amplitudes of Tethys and WAMIT"
                     : "x(t) = Re(X exp(+i omega t)) as WAMIT and Tethys (not Capytaine's convention)");
    nc.attribute(NC_GLOBAL, "dof_convention",
                 "added_mass[omega, radiating_dof=j, influenced_dof=i] = A_ij, force in mode i due to motion of "
                 "mode j");
    nc.close();
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw;
  }
  std::error_code error;
  fs::rename(tmp, file, error);
  if (error) {
    const std::string reason = error.message();
    fs::remove(tmp, error);
    throw InputError("cannot write " + file.string() + ": " + reason);
  }
}

}  // namespace tethys::io
