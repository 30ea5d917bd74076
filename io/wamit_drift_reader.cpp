// NAME.8 / NAME.9 reader (see the header).
#include "io/wamit_drift_reader.hpp"

#include "mesher/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

namespace tethys::io {
namespace {

bool read_number(std::istringstream& in, double& value) {
  std::string word;
  if (!(in >> word)) return false;
  std::replace(word.begin(), word.end(), 'D', 'E');
  std::replace(word.begin(), word.end(), 'd', 'e');
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return end == word.c_str() + word.size() && std::isfinite(value);
}

std::size_t index_of(std::vector<double>& values, double v) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (std::abs(values[i] - v) <= 1e-9 * std::max(1.0, std::abs(v))) return i;
  }
  values.push_back(v);
  return values.size() - 1;
}

}  // namespace

WamitMeanDrift read_wamit_mean_drift(const std::filesystem::path& file, const WamitScales& scales) {
  std::ifstream in(file);
  if (!in) throw InputError("cannot read " + file.string());
  WamitMeanDrift out;
  std::vector<std::vector<bool>> seen;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = file.string() + ":" + std::to_string(number) + ": ";
    std::istringstream words(line);
    double v[8];
    for (double& x : v) {
      if (!read_number(words, x)) throw InputError(where + "expected PER BETA1 BETA2 I |F| phase Re Im (8 numbers)");
    }
    const double period = v[0];
    const int mode = static_cast<int>(v[3]);
    if (!(period > 0)) throw InputError(where + "the period must be positive");
    if (v[3] != mode || mode < 1 || mode > 6) throw InputError(where + "mode I must be 1..6");
    if (std::abs(v[1] - v[2]) > 1e-9) throw InputError(where + "bidirectional row (BETA1 != BETA2) is not read");
    const std::size_t f = index_of(out.omega, 2 * std::numbers::pi / period);
    const std::size_t h = index_of(out.heading_deg, v[1]);
    if (out.drift.size() <= f) out.drift.resize(f + 1), seen.resize(f + 1);
    for (std::size_t g = 0; g <= f; ++g) {
      out.drift[g].resize(out.heading_deg.size(), bem::Vec6::Zero());
      seen[g].resize(out.heading_deg.size(), false);
    }
    const double scale = scales.rho * scales.g * std::pow(scales.ulen, mode >= 4 ? 2 : 1);
    out.drift[f][h](mode - 1) = v[6] * scale;
    seen[f][h] = true;
  }
  for (std::size_t f = 0; f < out.drift.size(); ++f) {
    out.drift[f].resize(out.heading_deg.size(), bem::Vec6::Zero());
    seen[f].resize(out.heading_deg.size(), false);
    for (std::size_t h = 0; h < out.heading_deg.size(); ++h) {
      if (!seen[f][h]) {
        throw InputError(file.string() + ": period " + std::to_string(2 * std::numbers::pi / out.omega[f]) +
                         " s has no heading " + std::to_string(out.heading_deg[h]) + " deg");
      }
    }
  }
  if (out.omega.empty()) throw InputError(file.string() + ": no mean-drift rows");
  return out;
}

}  // namespace tethys::io
