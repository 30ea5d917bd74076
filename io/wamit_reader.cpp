// WAMIT-format readers (.1, .2, .3, .hst); layouts and scalings are documented in wamit_reader.hpp.
#include "io/wamit_reader.hpp"

#include "bem/green_function.hpp"
#include "mesher/errors.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <string>
#include <system_error>
#include <utility>

namespace tethys::io {
namespace {

namespace fs = std::filesystem;

/// Number of rotational indices (modes 4, 5, 6) among 1-based modes.
int rotational(int mode) { return mode >= 4 ? 1 : 0; }

/// One non-blank line of a file, split into blank-separated tokens.
struct Line {
  int number;  ///< 1-based
  std::string text;
  std::vector<std::string> tokens;
};

/// A text file as data lines, with "FILE:LINE: " for messages.
class TextFile {
 public:
  explicit TextFile(const fs::path& path) : path_(path.string()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(path_ + ": no such file");
    if (!fs::is_regular_file(path, ec)) throw InputError(path_ + ": not a regular file");
    std::ifstream in(path);
    if (!in) throw InputError(path_ + ": cannot open the file");
    int number = 0;
    for (std::string text; std::getline(in, text);) {
      ++number;
      if (!text.empty() && text.back() == '\r') text.pop_back();  // files written on Windows
      std::vector<std::string> tokens = split(text);
      if (!tokens.empty()) lines_.push_back({number, std::move(text), std::move(tokens)});
    }
    if (in.bad()) throw InputError(path_ + ": reading the file failed");
    if (lines_.empty()) throw InputError(path_ + ": no data lines (empty file)");
  }

  [[nodiscard]] const std::vector<Line>& lines() const { return lines_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::string at(const Line& line) const { return path_ + ":" + std::to_string(line.number) + ": "; }

  /// Throws unless the line has between `least` and `most` tokens; `layout` names the columns.
  void expect_columns(const Line& line, std::size_t least, std::size_t most, const char* layout) const {
    if (line.tokens.size() < least || line.tokens.size() > most) {
      throw InputError(at(line) + "expected " + layout + " (" + std::to_string(least) +
                       (least == most ? "" : " or " + std::to_string(most)) + " numbers), found " +
                       std::to_string(line.tokens.size()) + ": '" + line.text + "'");
    }
  }

  /// Token k as a finite double; Fortran's D exponent and a leading '+' are accepted.
  [[nodiscard]] double number(const Line& line, std::size_t k, const char* what) const {
    std::string token = line.tokens[k];
    if (!token.empty() && token.front() == '+') token.erase(0, 1);
    for (char& c : token) {
      if (c == 'D' || c == 'd') c = 'E';
    }
    double value = 0;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    if (token.empty() || ec != std::errc() || ptr != end) {
      throw InputError(at(line) + what + ": '" + line.tokens[k] + "' is not a number");
    }
    if (!std::isfinite(value)) throw InputError(at(line) + what + " is not finite ('" + line.tokens[k] + "')");
    return value;
  }

  /// Token k as a rigid-body mode 1..6.
  [[nodiscard]] int mode(const Line& line, std::size_t k, const char* what) const {
    const std::string& token = line.tokens[k];
    int value = 0;
    const char* end = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(token.data(), end, value);
    if (token.empty() || ec != std::errc() || ptr != end) {
      throw InputError(at(line) + what + ": '" + token + "' is not an integer");
    }
    if (value < 1 || value > 6) {
      throw InputError(at(line) + what + " = " + token +
                       " is outside 1..6 (one body with its six rigid-body modes only)");
    }
    return value;
  }

 private:
  static std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::string current;
    for (char c : text) {
      if (std::isspace(static_cast<unsigned char>(c))) {
        if (!current.empty()) out.push_back(std::move(current));
        current.clear();
      } else {
        current.push_back(c);
      }
    }
    if (!current.empty()) out.push_back(std::move(current));
    return out;
  }

  std::string path_;
  std::vector<Line> lines_;
};

std::string general(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

double omega_of_period(double period) { return 2 * std::numbers::pi / period; }

/// Index of `value` in `keys` (exact match: the same printed number), appended if new.
std::size_t index_of(std::vector<double>& keys, double value) {
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (keys[k] == value) return k;
  }
  keys.push_back(value);
  return keys.size() - 1;
}

/// A 6×6 matrix being filled from lines, remembering where each pair came from.
struct MatrixLines {
  bem::Mat6 values{bem::Mat6::Zero()};
  int line_of[6][6]{};  ///< 0 = not given yet
  int first_line{0};

  void set(const TextFile& file, const Line& line, int i, int j, double value, const std::string& context) {
    if (line_of[i - 1][j - 1] != 0) {
      throw InputError(file.at(line) + "pair (" + std::to_string(i) + ", " + std::to_string(j) +
                       ") given twice" + context + " (first on line " + std::to_string(line_of[i - 1][j - 1]) + ")");
    }
    line_of[i - 1][j - 1] = line.number;
    if (first_line == 0) first_line = line.number;
    values(i - 1, j - 1) = value;
  }
};

/// read_wamit_excitation plus the first line of each period (for messages naming a line).
WamitExcitation read_excitation_lines(const TextFile& file, const WamitScales& scales, std::vector<int>& first_line) {
  const double rho_g = scales.rho * scales.g;
  std::vector<double> periods;
  // values[f][h], and the line that gave each mode (0 = none yet).
  std::vector<std::vector<bem::Vec6c>> values;
  std::vector<std::vector<std::array<int, 6>>> line_of;
  WamitExcitation out;
  for (const Line& line : file.lines()) {
    file.expect_columns(line, 7, 7, "PER BETA I |X| phase Re Im");
    const double period = file.number(line, 0, "PER");
    const double beta = file.number(line, 1, "BETA");
    const int i = file.mode(line, 2, "I");
    (void)file.number(line, 3, "|X|");
    (void)file.number(line, 4, "phase");
    const double re = file.number(line, 5, "Re X");
    const double im = file.number(line, 6, "Im X");
    if (!(period > 0)) {
      throw InputError(file.at(line) + "PER = " + line.tokens[0] +
                       ": excitation needs a positive wave period [s] (no ω = 0 / ∞ limits in .2/.3 files)");
    }
    const std::size_t f = index_of(periods, period);
    const std::size_t h = index_of(out.heading_deg, beta);
    if (f == values.size()) {
      values.emplace_back();
      line_of.emplace_back();
      first_line.push_back(line.number);
    }
    for (auto& row : values) row.resize(out.heading_deg.size(), bem::Vec6c::Zero());
    for (auto& row : line_of) row.resize(out.heading_deg.size(), std::array<int, 6>{});
    int& seen = line_of[f][h][static_cast<std::size_t>(i - 1)];
    if (seen != 0) {
      throw InputError(file.at(line) + "mode " + std::to_string(i) + " given twice for PER = " + line.tokens[0] +
                       " s, BETA = " + line.tokens[1] + " deg (first on line " + std::to_string(seen) + ")");
    }
    seen = line.number;
    const double scale = rho_g * std::pow(scales.ulen, 2 + rotational(i));
    values[f][h](i - 1) = std::complex<double>(re, im) * scale;
  }
  for (std::size_t f = 0; f < periods.size(); ++f) {
    for (std::size_t h = 0; h < out.heading_deg.size(); ++h) {
      bool any = false;
      for (int m : line_of[f][h]) any = any || m != 0;
      if (!any) {
        throw InputError(file.path() + ":" + std::to_string(first_line[f]) + ": period PER = " +
                         general(periods[f]) + " s (from this line on) has no lines for heading " +
                         general(out.heading_deg[h]) + " deg, which other periods have");
      }
    }
    out.omega.push_back(omega_of_period(periods[f]));
  }
  out.excitation = std::move(values);
  return out;
}

/// Path DIR/NAME.EXT for a stem DIR/NAME (NAME may contain dots).
fs::path with_extension(const fs::path& stem, const std::string& extension) {
  return fs::path(stem.string() + "." + extension);
}

/// Index of ω in `omega` within 1e-6 relative (periods printed to 7 digits in both files).
std::optional<std::size_t> find_frequency(const std::vector<double>& omega, double value) {
  for (std::size_t k = 0; k < omega.size(); ++k) {
    if (std::abs(omega[k] - value) <= 1e-6 * std::abs(value)) return k;
  }
  return std::nullopt;
}

}  // namespace

WamitRadiation read_wamit_radiation(const fs::path& path, const WamitScales& scales) {
  const TextFile file(path);
  std::vector<double> periods;
  std::vector<MatrixLines> a, b;
  MatrixLines a_zero, a_infinite;
  for (const Line& line : file.lines()) {
    file.expect_columns(line, 4, 5, "PER I J Abar Bbar");
    const double period = file.number(line, 0, "PER");
    const int i = file.mode(line, 1, "I");
    const int j = file.mode(line, 2, "J");
    const double a_bar = file.number(line, 3, "Abar");
    const double scale = scales.rho * std::pow(scales.ulen, 3 + rotational(i) + rotational(j));
    // WAMIT's limits: PER = -1 is the infinite period (ω = 0), PER = 0 the zero period (ω = ∞).
    if (period == -1.0 || period == 0.0) {
      if (line.tokens.size() == 5) (void)file.number(line, 4, "Bbar");  // some writers add B = 0
      MatrixLines& limit = period == -1.0 ? a_zero : a_infinite;
      limit.set(file, line, i, j, a_bar * scale, period == -1.0 ? " for PER = -1 (ω = 0)" : " for PER = 0 (ω = ∞)");
      continue;
    }
    if (!(period > 0)) {
      throw InputError(file.at(line) + "PER = " + line.tokens[0] +
                       ": a period must be positive, or -1 (ω = 0) or 0 (ω = ∞) for the limits");
    }
    file.expect_columns(line, 5, 5, "PER I J Abar Bbar");
    const double b_bar = file.number(line, 4, "Bbar");
    const std::size_t f = index_of(periods, period);
    if (f == a.size()) {
      a.emplace_back();
      b.emplace_back();
    }
    const std::string context = " for PER = " + line.tokens[0] + " s";
    a[f].set(file, line, i, j, a_bar * scale, context);
    b[f].set(file, line, i, j, b_bar * scale * omega_of_period(period), context);
  }
  WamitRadiation out;
  for (std::size_t f = 0; f < periods.size(); ++f) {
    out.omega.push_back(omega_of_period(periods[f]));
    out.added_mass.push_back(a[f].values);
    out.radiation_damping.push_back(b[f].values);
  }
  if (a_zero.first_line != 0) out.added_mass_zero_frequency = a_zero.values;
  if (a_infinite.first_line != 0) out.added_mass_infinite_frequency = a_infinite.values;
  return out;
}

WamitExcitation read_wamit_excitation(const fs::path& path, const WamitScales& scales) {
  const TextFile file(path);
  std::vector<int> first_line;
  return read_excitation_lines(file, scales, first_line);
}

bem::Mat6 read_wamit_hydrostatics(const fs::path& path, const WamitScales& scales) {
  const TextFile file(path);
  MatrixLines c;
  for (const Line& line : file.lines()) {
    file.expect_columns(line, 3, 3, "I J Cbar");
    const int i = file.mode(line, 0, "I");
    const int j = file.mode(line, 1, "J");
    const double c_bar = file.number(line, 2, "Cbar");
    const double scale = scales.rho * scales.g * std::pow(scales.ulen, 2 + rotational(i) + rotational(j));
    c.set(file, line, i, j, c_bar * scale, "");
  }
  return c.values;
}

bem::HydroDatabase read_wamit(const fs::path& stem_or_file, const WamitScales& scales) {
  if (!(scales.rho > 0) || !(scales.g > 0) || !(scales.ulen > 0) || !std::isfinite(scales.ulen) ||
      !(scales.depth > 0)) {
    throw std::invalid_argument("read_wamit: rho, g, ulen and depth must be positive");
  }
  fs::path stem = stem_or_file;
  const std::string extension = stem.extension().string();
  if (extension == ".1" || extension == ".2" || extension == ".3" || extension == ".hst") {
    stem.replace_extension();
  }

  bem::HydroDatabase db;
  db.name = stem.filename().string();
  db.environment.rho = scales.rho;
  db.environment.g = scales.g;
  db.environment.depth = scales.depth;

  const WamitRadiation radiation = read_wamit_radiation(with_extension(stem, "1"), scales);
  db.added_mass_zero_frequency = radiation.added_mass_zero_frequency;
  db.added_mass_infinite_frequency = radiation.added_mass_infinite_frequency;
  for (std::size_t f = 0; f < radiation.omega.size(); ++f) {
    bem::FrequencyResult r;
    r.omega = radiation.omega[f];
    r.wavenumber = bem::wavenumber_from_deep(r.omega * r.omega / scales.g, scales.depth);
    r.added_mass = radiation.added_mass[f];
    r.radiation_damping = radiation.radiation_damping[f];
    db.frequencies.push_back(std::move(r));
  }

  // NAME.3 first: its headings are the database's; NAME.2's are mapped onto them.
  bool have_headings = false;
  const std::string one = with_extension(stem, "1").string();
  for (const char* ext : {"3", "2"}) {
    const fs::path path = with_extension(stem, ext);
    std::error_code ec;
    if (!fs::exists(path, ec)) continue;
    const TextFile file(path);
    std::vector<int> first_line;
    const WamitExcitation x = read_excitation_lines(file, scales, first_line);
    std::vector<std::size_t> heading_index(x.heading_deg.size());
    if (!have_headings) {
      db.heading_deg = x.heading_deg;
      have_headings = true;
    }
    if (x.heading_deg.size() != db.heading_deg.size()) {
      throw InputError(path.string() + ": lists " + std::to_string(x.heading_deg.size()) + " headings, " +
                       with_extension(stem, "3").string() + " " + std::to_string(db.heading_deg.size()));
    }
    for (std::size_t h = 0; h < x.heading_deg.size(); ++h) {
      std::size_t k = 0;
      while (k < db.heading_deg.size() && std::abs(db.heading_deg[k] - x.heading_deg[h]) > 1e-9) ++k;
      if (k == db.heading_deg.size()) {
        throw InputError(path.string() + ": heading " + general(x.heading_deg[h]) + " deg is not in " +
                         with_extension(stem, "3").string());
      }
      heading_index[h] = k;
    }
    const bool haskind = std::string(ext) == "2";
    for (std::size_t f = 0; f < x.omega.size(); ++f) {
      const auto k = find_frequency(radiation.omega, x.omega[f]);
      if (!k) {
        throw InputError(path.string() + ":" + std::to_string(first_line[f]) + ": period " +
                         general(2 * std::numbers::pi / x.omega[f]) + " s is not in " + one);
      }
      std::vector<bem::Vec6c>& target =
          haskind ? db.frequencies[*k].excitation_haskind : db.frequencies[*k].excitation_diffraction;
      target.assign(db.heading_deg.size(), bem::Vec6c::Zero());
      for (std::size_t h = 0; h < x.heading_deg.size(); ++h) target[heading_index[h]] = x.excitation[f][h];
    }
  }

  const fs::path hst = with_extension(stem, "hst");
  std::error_code ec;
  if (fs::exists(hst, ec)) db.hydrostatics.stiffness = read_wamit_hydrostatics(hst, scales);
  return db;
}

}  // namespace tethys::io
