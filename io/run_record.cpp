// Run record, result checkpoint and the resume scan (see run_record.hpp).
#include "io/run_record.hpp"

#include "io/health_report.hpp"
#include "mesher/errors.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <system_error>

namespace tethys::io {
namespace {

namespace fs = std::filesystem;

template <typename... Args>
std::string format(const char* pattern, Args... args) {
  char buffer[256];
  const int n = std::snprintf(buffer, sizeof buffer, pattern, args...);
  return std::string(buffer, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buffer) - 1)));
}

/// 17 significant digits: the shortest form that reads back as the same double.
std::string exact(double value) { return format("%.17g", value); }

std::string reason(int error) { return error ? ": " + std::generic_category().message(error) : std::string(); }

std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += format("\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string json_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t k = 0; k < values.size(); ++k) out += (k ? ", " : "") + exact(values[k]);
  return out + "]";
}

/// The record's lines, in order: key and JSON value text.
std::vector<std::pair<std::string, std::string>> record_fields(const RunSettings& s, bool complete) {
  return {
      {"format", json_string("tethys run record 1")},
      {"status", json_string(complete ? "complete" : "incomplete")},
      {"mesh", json_string(s.mesh_path)},
      {"mesh_fingerprint", json_string(s.mesh_fingerprint)},
      {"panels", std::to_string(s.panels)},
      {"ulen_m", exact(s.ulen)},
      {"omega_rad_s", json_list(s.omega)},
      {"heading_deg", json_list(s.heading_deg)},
      {"depth_m", std::isinf(s.depth) ? json_string("inf") : exact(s.depth)},
      {"rho_kg_m3", exact(s.rho)},
      {"g_m_s2", exact(s.g)},
      {"reference_point_m", json_list({s.reference_point[0], s.reference_point[1], s.reference_point[2]})},
      {"symmetry", json_string(s.symmetry)},
      {"lid", s.lid ? "true" : "false"},
  };
}

/// What each compared key is called on the command line, for the refusal message.
std::string described(const std::string& key) {
  static const std::map<std::string, std::string> names{
      {"mesh_fingerprint", "mesh geometry (--mesh)"}, {"panels", "panel count (--mesh)"},
      {"ulen_m", "ULEN of the mesh file"},            {"omega_rad_s", "frequencies (--omega)"},
      {"heading_deg", "headings (--heading)"},        {"depth_m", "depth (--depth)"},
      {"rho_kg_m3", "density (--rho)"},                {"g_m_s2", "gravity (--g or GRAV)"},
      {"reference_point_m", "reference point (--ref)"}, {"symmetry", "symmetry planes (--symmetry)"},
      {"lid", "irregular-frequency removal (--lid)"}, {"format", "record format"}};
  const auto it = names.find(key);
  return it == names.end() ? key : it->second;
}

std::string shortened(const std::string& text) { return text.size() <= 60 ? text : text.substr(0, 57) + "..."; }

/// Parses the record written by write_run_record: one `"key": value` per line.
std::map<std::string, std::string> parse_record(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError("--resume: cannot read " + path.string());
  std::map<std::string, std::string> fields;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '{' || line[first] == '}') continue;
    const auto colon = line.find("\": ", first);
    if (line[first] != '"' || colon == std::string::npos) {
      throw InputError("--resume: " + path.string() + ":" + std::to_string(number) +
                       ": not a line of a Tethys run record; run without --resume to start over");
    }
    std::string value = line.substr(colon + 3);
    if (!value.empty() && value.back() == ',') value.pop_back();
    fields[line.substr(first + 1, colon - first - 1)] = value;
  }
  return fields;
}

// ----- streamed files: complete blocks per frequency -----

struct Line {
  std::size_t begin, end;  // [begin, end) without the '\n'
};

/// Whole lines of a file (a trailing fragment without '\n' is left out: it is a cut-off write).
struct LinedFile {
  fs::path path;
  std::string text;
  std::vector<Line> lines;
  bool exists{false};

  explicit LinedFile(fs::path p) : path(std::move(p)) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;
    exists = true;
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text = buffer.str();
    std::size_t start = 0;
    for (std::size_t pos; (pos = text.find('\n', start)) != std::string::npos; start = pos + 1) {
      lines.push_back({start, pos});
    }
  }
  [[nodiscard]] std::string_view line(std::size_t k) const {
    return std::string_view(text).substr(lines[k].begin, lines[k].end - lines[k].begin);
  }
};

/// Byte offsets after each complete frequency block: ends[k] = end of block k (size = number of
/// complete blocks); `start` = the offset where block 0 begins.
struct Blocks {
  std::size_t start{0};
  std::vector<std::size_t> ends;
};

double period(double omega) { return 2 * std::numbers::pi / omega; }  // as io/wamit_writer.cpp

std::optional<int> column_int(std::string_view line, std::size_t from, std::size_t width) {
  const std::string field(line.substr(from, width));
  char* end = nullptr;
  const long v = std::strtol(field.c_str(), &end, 10);
  if (field.find_first_not_of(' ') == std::string::npos || *end != '\0') return std::nullopt;
  return static_cast<int>(v);
}

/// NAME.1: "%14.6E%6d%6d%14.6E%14.6E" lines (54 characters), pairs increasing, ending at 6 6.
Blocks radiation_blocks(const LinedFile& f, const std::vector<double>& omega) {
  Blocks b;
  std::size_t k = 0;  // line index
  for (const double w : omega) {
    const std::string per = format("%14.6E", period(w));
    int last = 0;
    bool closed = false;
    while (k < f.lines.size()) {
      const std::string_view line = f.line(k);
      if (line.size() != 54 || line.substr(0, 14) != per) return b;
      const auto i = column_int(line, 14, 6), j = column_int(line, 20, 6);
      if (!i || !j || *i < 1 || *i > 6 || *j < 1 || *j > 6 || 6 * *i + *j <= last) return b;
      last = 6 * *i + *j;
      ++k;
      if (*i == 6 && *j == 6) {
        closed = true;
        break;
      }
    }
    if (!closed) return b;
    b.ends.push_back(f.lines[k - 1].end + 1);
  }
  return b;
}

/// NAME.2 / NAME.3: "%14.6E%14.6E%6d" + 4 x "%14.6E" (90 characters), heading outer, mode inner.
Blocks excitation_blocks(const LinedFile& f, const std::vector<double>& omega, const std::vector<double>& heading) {
  Blocks b;
  std::size_t k = 0;
  for (const double w : omega) {
    for (const double beta : heading) {
      for (int mode = 1; mode <= 6; ++mode, ++k) {
        if (k >= f.lines.size()) return b;
        const std::string_view line = f.line(k);
        if (line.size() != 90 || line.substr(0, 34) != format("%14.6E%14.6E%6d", period(w), beta, mode)) return b;
      }
    }
    b.ends.push_back(f.lines[k - 1].end + 1);
  }
  return b;
}

/// NAME.health.txt and NAME.results.txt: '#' header lines, then one line per frequency that starts
/// with `prefix(omega)` and satisfies `valid`.
template <typename Prefix, typename Valid>
Blocks line_blocks(const LinedFile& f, const std::vector<double>& omega, Prefix prefix, Valid valid) {
  Blocks b;
  std::size_t k = 0;
  while (k < f.lines.size() && f.line(k).starts_with("#")) ++k;
  if (k == 0) return b;  // no header: not a file of ours
  b.start = f.lines[k - 1].end + 1;
  for (const double w : omega) {
    if (k >= f.lines.size()) return b;
    const std::string_view line = f.line(k);
    if (!line.starts_with(prefix(w)) || !valid(std::string(line))) return b;
    b.ends.push_back(f.lines[k].end + 1);
    ++k;
  }
  return b;
}

/// The mean drift sets of a result in the checkpoint's order (mask bit `set`): momentum fixed,
/// momentum floating, pressure fixed, pressure floating.
template <typename Result>
auto& drift_set(Result& r, int set) {
  auto& method = set < 2 ? r.drift_momentum : r.drift_pressure;
  return set % 2 == 0 ? method.fixed : method.floating;
}

/// Reads one line of NAME.results.txt; nullopt if malformed or not for `headings` headings.
std::optional<bem::FrequencyResult> parse_result_line(const std::string& line, std::size_t headings) {
  std::vector<double> v;
  const char* p = line.c_str();
  while (*p != '\0') {
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(p, &end);
    if (end == p) return std::nullopt;
    v.push_back(x);
    p = end;
    if (*p == ' ') ++p;
    else if (*p != '\0') return std::nullopt;
  }
  const std::size_t per_heading = 3 * 12;
  if (v.size() < 75 || v[74] != static_cast<double>(headings) || v.size() < 75 + headings * per_heading) {
    return std::nullopt;
  }
  // Then the mean drift (ResultCheckpoint::write): a mask of the sets present and their values;
  // a line without it (written before drift was checkpointed) has no drift.
  const std::size_t drift_at = 75 + headings * per_heading;
  int drift_mask = 0;
  if (v.size() > drift_at) {
    const double mask = v[drift_at];
    if (!(mask >= 0 && mask <= 15 && mask == std::floor(mask))) return std::nullopt;
    drift_mask = static_cast<int>(mask);
    const std::size_t sets = static_cast<std::size_t>(std::popcount(static_cast<unsigned>(drift_mask)));
    if (v.size() != drift_at + 1 + sets * headings * 6) return std::nullopt;
  }
  bem::FrequencyResult r;
  r.omega = v[0];
  r.wavenumber = v[1];
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      r.added_mass(i, j) = v[2 + 6 * i + j];
      r.radiation_damping(i, j) = v[38 + 6 * i + j];
    }
  }
  std::size_t at = 75;
  auto complex6 = [&]() {
    bem::Vec6c x;
    for (int i = 0; i < 6; ++i, at += 2) x(i) = {v[at], v[at + 1]};
    return x;
  };
  for (std::size_t h = 0; h < headings; ++h) {
    r.excitation_diffraction.push_back(complex6());
    r.excitation_haskind.push_back(complex6());
    r.froude_krylov.push_back(complex6());
  }
  at = drift_at + 1;
  for (int set = 0; set < 4; ++set) {
    if (!(drift_mask & (1 << set))) continue;
    std::vector<bem::Vec6>& drift = drift_set(r, set);
    for (std::size_t h = 0; h < headings; ++h) {
      bem::Vec6 f;
      for (int i = 0; i < 6; ++i) f(i) = v[at++];
      drift.push_back(f);
    }
  }
  return r;
}

fs::path results_path(const fs::path& directory, const std::string& name) { return directory / (name + ".results.txt"); }

/// The files written beside the five streamed ones, one line per period (and heading, mode or
/// point), in frequency order and without a header: the mean drift NAME.8 and NAME.9, their
/// NAME_fixed twins (with --cog), the field points' NAME.5p and NAME.6p.
const char* const side_files[] = {".8", ".9", "_fixed.8", "_fixed.9", ".5p", ".6p"};

/// Cuts `path` after its leading lines whose period (the first field) is one of `periods`, so
/// that the lines of a frequency written before a kill, but not checkpointed, do not stay twice.
void keep_complete_periods(const fs::path& path, const std::vector<double>& periods) {
  std::error_code error;
  if (!fs::exists(path, error)) return;
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t keep = 0;
  while (keep < text.size()) {
    const std::size_t end = text.find('\n', keep);
    if (end == std::string::npos) break;  // a line cut off by the kill
    char* after = nullptr;
    const double period = std::strtod(text.c_str() + keep, &after);
    const bool complete = after != text.c_str() + keep &&
                          std::any_of(periods.begin(), periods.end(), [&](double p) { return std::abs(period - p) <= 1e-5 * p; });
    if (!complete) break;
    keep = end + 1;
  }
  if (keep == text.size()) return;
  fs::resize_file(path, keep, error);
  if (error) throw InputError("--resume: cannot truncate " + path.string() + ": " + error.message());
}

}  // namespace

std::string mesh_fingerprint(const PanelMesh& mesh) {
  std::uint64_t hash = 14695981039346656037ULL;  // FNV-1a 64 offset basis
  auto mix = [&hash](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) {
      hash ^= bytes[k];
      hash *= 1099511628211ULL;  // FNV prime
    }
  };
  for (std::size_t i = 0; i < mesh.size(); ++i) {
    const Panel& p = mesh.panels[i];
    const std::int32_t count = p.vertex_count;
    mix(&count, sizeof count);
    for (int k = 0; k < p.vertex_count; ++k) {
      for (int c = 0; c < 3; ++c) {
        const double x = p.vertices[k][c] == 0 ? 0.0 : p.vertices[k][c];  // -0 and 0 alike
        mix(&x, sizeof x);
      }
    }
    const auto kind = static_cast<std::uint8_t>(i < mesh.kind.size() ? mesh.kind[i] : PanelKind::hull);
    mix(&kind, sizeof kind);
  }
  return format("%016llx", static_cast<unsigned long long>(hash));
}

fs::path run_record_path(const fs::path& directory, const std::string& name) {
  return directory / (name + ".run.json");
}

void write_run_record(const fs::path& directory, const std::string& name, const RunSettings& settings, bool complete) {
  std::error_code error;
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    throw InputError("cannot create output directory " + directory.string() +
                     (error ? ": " + error.message() : ": a file of that name exists"));
  }
  const fs::path path = run_record_path(directory, name);
  const fs::path temporary = path.string() + ".tmp";
  std::string text = "{\n";
  const auto fields = record_fields(settings, complete);
  for (std::size_t k = 0; k < fields.size(); ++k) {
    text += "  " + json_string(fields[k].first) + ": " + fields[k].second + (k + 1 < fields.size() ? ",\n" : "\n");
  }
  text += "}\n";
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot write " + temporary.string() + reason(errno));
    out << text;
    out.flush();
    if (!out) throw InputError("writing " + temporary.string() + " failed" + reason(errno));
  }
  fs::rename(temporary, path, error);
  if (error) throw InputError("cannot write " + path.string() + ": " + error.message());
}

std::vector<fs::path> existing_results(const fs::path& directory, const std::string& name) {
  std::vector<fs::path> found;
  for (const char* extension : {".1", ".2", ".3", ".hst", ".health.txt", ".results.txt", ".nc", ".run.json"}) {
    const fs::path path = directory / (name + extension);
    std::error_code error;
    if (fs::exists(path, error)) found.push_back(path);
  }
  return found;
}

ResumePoint prepare_resume(const fs::path& directory, const std::string& name, const RunSettings& settings) {
  ResumePoint point;
  const fs::path record = run_record_path(directory, name);
  std::error_code error;
  if (!fs::exists(record, error)) {
    for (const fs::path& path : existing_results(directory, name)) {
      if (path.extension() != ".1" && path.extension() != ".2" && path.extension() != ".3") continue;
      throw InputError("--resume: " + path.string() + " exists but " + record.filename().string() +
                       " does not, so the settings of that run are unknown; run without --resume to start over");
    }
    return point;  // nothing to resume
  }
  const std::map<std::string, std::string> found = parse_record(record);
  for (const auto& [key, value] : record_fields(settings, false)) {
    if (key == "status" || key == "mesh") continue;
    const auto it = found.find(key);
    if (it == found.end()) {
      throw InputError("--resume: " + record.string() + " has no \"" + key +
                       "\"; it is not a Tethys run record of this version; run without --resume to start over");
    }
    if (it->second != value) {
      throw InputError("--resume: " + record.string() + " was written with other " + described(key) + " (" +
                       shortened(it->second) + " there, " + shortened(value) +
                       " now); run without --resume to start over, or with the same settings");
    }
  }
  point.earlier_run = true;
  const auto status = found.find("status");
  point.earlier_complete = status != found.end() && status->second == "\"complete\"";

  // Complete blocks of the five streamed files; the resume point is the fewest.
  std::vector<LinedFile> files;
  for (const char* extension : {".1", ".2", ".3", ".health.txt", ".results.txt"}) {
    files.emplace_back(directory / (name + extension));
  }
  const std::vector<double>& omega = settings.omega;
  const std::size_t headings = settings.heading_deg.size();
  std::vector<Blocks> blocks;
  blocks.push_back(radiation_blocks(files[0], omega));
  blocks.push_back(excitation_blocks(files[1], omega, settings.heading_deg));
  blocks.push_back(excitation_blocks(files[2], omega, settings.heading_deg));
  blocks.push_back(line_blocks(
      files[3], omega, [](double w) { return format("%14.6E", w); },
      [](const std::string& line) { return parse_health_line(line).has_value(); }));
  blocks.push_back(line_blocks(
      files[4], omega, [](double w) { return exact(w) + " "; },
      [headings](const std::string& line) { return parse_result_line(line, headings).has_value(); }));
  std::size_t complete = omega.size();
  for (const Blocks& b : blocks) complete = std::min(complete, b.ends.size());
  point.complete_frequencies = complete;
  if (complete == 0) return point;  // the caller starts the files afresh

  for (std::size_t f = 0; f < files.size(); ++f) {
    const std::size_t keep = blocks[f].ends[complete - 1];
    if (keep == files[f].text.size()) continue;
    fs::resize_file(files[f].path, keep, error);
    if (error) throw InputError("--resume: cannot truncate " + files[f].path.string() + ": " + error.message());
  }
  std::vector<double> periods;  // as the WAMIT files print them; ω = 0 and ∞ have no side lines
  for (std::size_t k = 0; k < complete; ++k) {
    if (omega[k] > 0 && std::isfinite(omega[k])) periods.push_back(2 * std::numbers::pi / omega[k]);
  }
  for (const char* extension : side_files) keep_complete_periods(directory / (name + extension), periods);
  for (std::size_t k = 0; k < complete; ++k) {
    const LinedFile& f = files[4];
    const std::size_t begin = k == 0 ? blocks[4].start : blocks[4].ends[k - 1];
    const std::string line = f.text.substr(begin, blocks[4].ends[k] - 1 - begin);
    point.results.push_back(*parse_result_line(line, headings));
  }
  return point;
}

ResultCheckpoint::ResultCheckpoint(const fs::path& directory, const std::string& name, bool fresh)
    : path_(results_path(directory, name)) {
  errno = 0;
  file_ = std::fopen(path_.c_str(), fresh ? "w" : "a");
  if (!file_) throw InputError("cannot write " + path_.string() + reason(errno));
  if (fresh) {
    std::fputs("# Tethys results, one line per frequency, for tethys solve --resume (io/run_record.hpp): omega "
               "wavenumber A[36] B[36] headings, then per heading X_diffraction X_Haskind X_Froude-Krylov "
               "(6 x re im each); then the mean drift: mask (1 momentum fixed, 2 momentum floating, 4 pressure "
               "fixed, 8 pressure floating) and 6 components per heading of each set present; SI\n",
               file_);
    if (std::fflush(file_) != 0) throw InputError("writing " + path_.string() + " failed" + reason(errno));
  }
}

ResultCheckpoint::~ResultCheckpoint() {
  if (file_) std::fclose(file_);
}

void ResultCheckpoint::write(const bem::FrequencyResult& r) {
  std::string line = exact(r.omega) + " " + exact(r.wavenumber);
  for (const bem::Mat6* m : {&r.added_mass, &r.radiation_damping}) {
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) line += " " + exact((*m)(i, j));
    }
  }
  const std::size_t headings = r.excitation_diffraction.size();
  line += " " + std::to_string(headings);
  for (std::size_t h = 0; h < headings; ++h) {
    for (const std::vector<bem::Vec6c>* x : {&r.excitation_diffraction, &r.excitation_haskind, &r.froude_krylov}) {
      for (int i = 0; i < 6; ++i) {
        const std::complex<double> value = h < x->size() ? (*x)[h](i) : std::complex<double>(NAN, NAN);
        line += " " + exact(value.real()) + " " + exact(value.imag());
      }
    }
  }
  // The mean drift, so that a resumed run's NAME.nc and NAME_drift_damping.csv have it too.
  int drift_mask = 0;
  for (int set = 0; set < 4; ++set) {
    if (headings > 0 && drift_set(r, set).size() == headings) drift_mask |= 1 << set;
  }
  line += " " + std::to_string(drift_mask);
  for (int set = 0; set < 4; ++set) {
    if (!(drift_mask & (1 << set))) continue;
    for (const bem::Vec6& f : drift_set(r, set)) {
      for (int i = 0; i < 6; ++i) line += " " + exact(f(i));
    }
  }
  line += "\n";
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    throw InputError("writing " + path_.string() + " failed" + reason(errno));
  }
}

}  // namespace tethys::io
