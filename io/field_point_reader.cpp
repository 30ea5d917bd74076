// Field-point CSV reader (see the header; layout in docs/file_formats.md).
#include "io/field_point_reader.hpp"

#include "mesher/errors.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace tethys::io {
namespace {

// The fields of one CSV line, trimmed.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) {
    const auto a = f.find_first_not_of(" \t\r"), b = f.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? std::string() : f.substr(a, b - a + 1));
  }
  return out;
}

bool number(const std::string& text, double& value) {
  if (text.empty()) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(value);
}

}  // namespace

std::vector<Vec3> read_field_points(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read field points " + file.string());
  std::vector<Vec3> points;
  std::string line;
  int line_number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::vector<std::string> f = fields(line);
    if (f.empty() || (f.size() == 1 && f[0].empty()) || f[0].rfind('#', 0) == 0) continue;
    const std::string where = file.string() + ":" + std::to_string(line_number);
    double probe;
    if (!header) {
      header = true;
      if (number(f[0], probe)) throw InputError(where + ": the first line must be a header (e.g. x,y,z), not a point");
      continue;
    }
    Vec3 p;
    if (f.size() != 3 || !number(f[0], p.x()) || !number(f[1], p.y()) || !number(f[2], p.z())) {
      throw InputError(where + ": a field point is three finite numbers x,y,z [m]: '" + line + "'");
    }
    if (p.z() > 0) throw InputError(where + ": field point above the free surface (z = " + f[2] + " > 0)");
    points.push_back(p);
  }
  if (points.empty()) throw InputError(file.string() + ": no field points");
  return points;
}

}  // namespace tethys::io
