// WAMIT-format writers (.1, .2, .3, .hst); the layout and the non-dimensional forms are documented
// in wamit_writer.hpp.
#include "io/wamit_writer.hpp"

#include "mesher/errors.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <system_error>

namespace tethys::io {
namespace {

/// Number of rotational indices (modes 4, 5, 6) among the 1-based modes i, j.
int rotational(int i) { return i >= 4 ? 1 : 0; }

/// WAMIT's line formats (wamit_writer.hpp). Kept as the single source of the column widths.
constexpr const char* radiation_line = "%14.6E%6d%6d%14.6E%14.6E\n";
constexpr const char* radiation_limit_line = "%14.6E%6d%6d%14.6E\n";
constexpr const char* excitation_line = "%14.6E%14.6E%6d%14.6E%14.6E%14.6E%14.6E\n";
constexpr const char* hydrostatics_line = "%6d%6d %14.6E\n";
constexpr const char* drift_line = "%14.6E%14.6E%14.6E%6d%14.6E%14.6E%14.6E%14.6E\n";
constexpr const char* field_point_head = "%14.6E%14.6E%6d";
constexpr const char* complex_columns = "%14.6E%14.6E%14.6E%14.6E";

/// printf into a std::string (lines here are far below the buffer size).
template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[256];
  const int n = std::snprintf(buffer, sizeof buffer, pattern, args...);
  return std::string(buffer, static_cast<std::size_t>(n > 0 ? n : 0));
}

/// -0 prints as "-0.000000E+00"; WAMIT files have "0.000000E+00".
double clean(double value) { return value == 0 ? 0.0 : value; }

std::ofstream open(const std::filesystem::path& file, bool append = false) {
  errno = 0;
  std::ofstream out(file, std::ios::out | (append ? std::ios::app : std::ios::trunc));
  if (!out) {
    const int reason = errno;
    throw InputError("cannot create " + file.string() +
                     (reason ? ": " + std::generic_category().message(reason) : std::string()));
  }
  return out;
}

void flush(std::ofstream& out, const std::filesystem::path& file) {
  out.flush();
  if (!out) throw std::runtime_error("writing " + file.string() + " failed");
}

}  // namespace

WamitWriter::WamitWriter(const std::filesystem::path& directory, const std::string& name,
                         const bem::Environment& environment, std::vector<double> heading_deg,
                         double ulen, bool append)
    : directory_(directory),
      name_(name),
      environment_(environment),
      heading_deg_(std::move(heading_deg)),
      ulen_(ulen),
      append_(append) {
  if (!(environment.rho > 0) || !(environment.g > 0) || !(ulen > 0) || !std::isfinite(ulen)) {
    throw std::invalid_argument("WamitWriter: rho, g and ulen must be positive");
  }
  if (name.empty()) throw std::invalid_argument("WamitWriter: empty file name");
  std::error_code error;
  std::filesystem::create_directories(directory_, error);
  if (error || !std::filesystem::is_directory(directory_)) {
    throw InputError("cannot create output directory " + directory_.string() +
                     (error ? ": " + error.message() : ": a file of that name exists"));
  }
  added_mass_ = open(path("1"), append);
  haskind_ = open(path("2"), append);
  diffraction_ = open(path("3"), append);
}

std::filesystem::path WamitWriter::path(const std::string& extension) const {
  return directory_ / (name_ + "." + extension);
}

void WamitWriter::write(const bem::FrequencyResult& result) {
  const double omega = result.omega;
  if (!(omega >= 0)) throw std::invalid_argument("WamitWriter::write: omega must be >= 0");
  const bool zero_frequency = omega == 0;
  const bool infinite_frequency = std::isinf(omega);
  const bool limit = zero_frequency || infinite_frequency;
  // WAMIT marks the limits by PER = -1 (ω = 0, infinite period) and PER = 0 (ω = ∞).
  const double period = zero_frequency ? -1.0 : infinite_frequency ? 0.0 : 2 * std::numbers::pi / omega;

  const double rho = environment_.rho;
  bem::Mat6 a_bar, b_bar;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double scale = rho * std::pow(ulen_, 3 + rotational(i + 1) + rotational(j + 1));
      a_bar(i, j) = clean(result.added_mass(i, j) / scale);
      b_bar(i, j) = limit ? 0.0 : clean(result.radiation_damping(i, j) / (scale * omega));
    }
  }
  // WAMIT leaves out pairs that are zero; "zero" relative to the largest diagonal term, so that
  // round-off couplings of a symmetric body (1e-16 × A11) do not fill the file.
  const double a_floor = 1e-12 * a_bar.diagonal().cwiseAbs().maxCoeff();
  const double b_floor = 1e-12 * b_bar.diagonal().cwiseAbs().maxCoeff();
  std::string lines;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const bool keep = i == j || std::abs(a_bar(i, j)) > a_floor || std::abs(b_bar(i, j)) > b_floor;
      if (!keep) continue;
      lines += limit ? format(radiation_limit_line, period, i + 1, j + 1, a_bar(i, j))
                     : format(radiation_line, period, i + 1, j + 1, a_bar(i, j), b_bar(i, j));
    }
  }
  added_mass_ << lines;
  flush(added_mass_, path("1"));
  if (limit) return;  // excitation vanishes (ω = 0) or is not defined (ω = ∞) at the limits
  write_excitation(haskind_, "2", period, result.excitation_haskind);
  write_excitation(diffraction_, "3", period, result.excitation_diffraction);
}

void WamitWriter::write_excitation(std::ofstream& file, const std::string& extension, double period,
                                   const std::vector<bem::Vec6c>& excitation) {
  if (excitation.empty()) return;
  if (excitation.size() != heading_deg_.size()) {
    throw std::invalid_argument("WamitWriter::write: " + std::to_string(excitation.size()) +
                                " excitation vectors for " + std::to_string(heading_deg_.size()) +
                                " headings (" + path(extension).string() + ")");
  }
  const double rho_g = environment_.rho * environment_.g;
  std::string lines;
  for (std::size_t h = 0; h < excitation.size(); ++h) {
    for (int i = 0; i < 6; ++i) {
      const std::complex<double> x = excitation[h](i) / (rho_g * std::pow(ulen_, 2 + rotational(i + 1)));
      const std::complex<double> x_bar(clean(x.real()), clean(x.imag()));
      const double phase_deg = std::arg(x_bar) * 180.0 / std::numbers::pi;
      lines += format(excitation_line, period, heading_deg_[h], i + 1, std::abs(x_bar), phase_deg,
                      x_bar.real(), x_bar.imag());
    }
  }
  file << lines;
  flush(file, path(extension));
}

namespace {

// |x|, phase [deg], Re, Im with -0 cleaned.
std::string complex_fields(std::complex<double> x) {
  const std::complex<double> c(clean(x.real()), clean(x.imag()));
  return format(complex_columns, std::abs(c), std::arg(c) * 180.0 / std::numbers::pi, c.real(), c.imag());
}

void write_drift_lines(std::ofstream& file, const std::filesystem::path& path, double period,
                       const std::vector<double>& heading_deg, const std::vector<bem::Vec6>& drift,
                       const std::vector<int>& modes, double rho_g, double ulen) {
  if (drift.size() != heading_deg.size()) {
    throw std::invalid_argument("WamitWriter::write_drift: " + std::to_string(drift.size()) + " drift vectors for " +
                                std::to_string(heading_deg.size()) + " headings (" + path.string() + ")");
  }
  std::string lines;
  for (std::size_t h = 0; h < drift.size(); ++h) {
    for (int i : modes) {
      const double f = clean(drift[h](i - 1) / (rho_g * std::pow(ulen, 1 + rotational(i))));
      lines += format(drift_line, period, heading_deg[h], heading_deg[h], i, std::abs(f), f < 0 ? 180.0 : 0.0, f, 0.0);
    }
  }
  file << lines;
  flush(file, path);
}

}  // namespace

void WamitWriter::write_drift(const bem::FrequencyResult& result) {
  const bem::FrequencyResult::MeanDriftSet& m = result.drift_momentum;
  const bem::FrequencyResult::MeanDriftSet& p = result.drift_pressure;
  if (m.fixed.empty() && p.fixed.empty()) return;
  if (!(result.omega > 0) || std::isinf(result.omega)) return;  // no waves at the limits
  const double period = 2 * std::numbers::pi / result.omega, rho_g = environment_.rho * environment_.g;
  const bool floating = !m.floating.empty() || !p.floating.empty();
  auto ensure = [&](std::ofstream& file, const std::string& stem, const std::string& extension) {
    if (!file.is_open()) file = open(directory_ / (stem + "." + extension), append_);
  };
  const std::vector<int> momentum_modes{1, 2, 6}, pressure_modes{1, 2, 3, 4, 5, 6};
  const std::string fixed_stem = name_ + "_fixed";
  if (!m.fixed.empty()) {
    ensure(drift_momentum_, name_, "8");
    write_drift_lines(drift_momentum_, path("8"), period, heading_deg_, floating && !m.floating.empty() ? m.floating : m.fixed,
                      momentum_modes, rho_g, ulen_);
    if (floating) {
      ensure(drift_momentum_fixed_, fixed_stem, "8");
      write_drift_lines(drift_momentum_fixed_, directory_ / (fixed_stem + ".8"), period, heading_deg_, m.fixed, momentum_modes,
                        rho_g, ulen_);
    }
  }
  if (!p.fixed.empty()) {
    ensure(drift_pressure_, name_, "9");
    write_drift_lines(drift_pressure_, path("9"), period, heading_deg_, floating && !p.floating.empty() ? p.floating : p.fixed,
                      pressure_modes, rho_g, ulen_);
    if (floating) {
      ensure(drift_pressure_fixed_, fixed_stem, "9");
      write_drift_lines(drift_pressure_fixed_, directory_ / (fixed_stem + ".9"), period, heading_deg_, p.fixed, pressure_modes,
                        rho_g, ulen_);
    }
  }
}

void WamitWriter::write_field_points(const bem::FieldPointResponse& r) {
  if (r.points.empty() || !(r.omega > 0) || std::isinf(r.omega)) return;
  const double period = 2 * std::numbers::pi / r.omega;
  const double rho_g = environment_.rho * environment_.g;
  const bool floating = r.floating();
  const Eigen::MatrixXcd& eta = floating ? r.elevation_floating : r.elevation;
  const Eigen::MatrixXcd& pressure = floating ? r.pressure_floating : r.pressure;
  const std::array<Eigen::MatrixXcd, 3>& velocity = floating ? r.velocity_floating : r.velocity;
  std::string surface, below;
  for (std::size_t h = 0; h < heading_deg_.size(); ++h) {
    const Eigen::Index b = static_cast<Eigen::Index>(h);
    for (std::size_t q = 0; q < r.points.size(); ++q) {
      const Eigen::Index i = static_cast<Eigen::Index>(q);
      const std::string head = format(field_point_head, period, heading_deg_[h], static_cast<int>(q + 1));
      if (r.on_free_surface[q]) {
        surface += head + complex_fields(eta(i, b)) + "\n";
      } else {
        std::string line = head + complex_fields(pressure(i, b) / rho_g);
        for (int c = 0; c < 3; ++c) line += complex_fields(velocity[c](i, b) / r.omega);
        below += line + "\n";
      }
    }
  }
  if (!surface.empty()) {
    if (!elevation_.is_open()) elevation_ = open(path("6p"), append_);
    elevation_ << surface;
    flush(elevation_, path("6p"));
  }
  if (!below.empty()) {
    if (!kinematics_.is_open()) kinematics_ = open(path("5p"), append_);
    kinematics_ << below;
    flush(kinematics_, path("5p"));
  }
}

void WamitWriter::write_hydrostatics(const bem::Hydrostatics& hydrostatics) {
  const std::filesystem::path file = path("hst");
  std::ofstream out = open(file);
  const double rho_g = environment_.rho * environment_.g;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double scale = rho_g * std::pow(ulen_, 2 + rotational(i + 1) + rotational(j + 1));
      out << format(hydrostatics_line, i + 1, j + 1, clean(hydrostatics.stiffness(i, j) / scale));
    }
  }
  flush(out, file);
}

}  // namespace tethys::io
