// WAMIT-format writers (.1, .2, .3, .hst); the layout and the non-dimensional forms are documented
// in wamit_writer.hpp.
#include "io/wamit_writer.hpp"

#include "mesher/errors.hpp"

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
      ulen_(ulen) {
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
