// Sea states and scatter diagrams (see sea_state.hpp).
#include "motion/sea_state.hpp"

#include "mesher/errors.hpp"

#include <cmath>
#include <cstdio>

namespace tethys::motion {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

}  // namespace

void check_scatter_diagram(const ScatterDiagram& d) {
  const std::string where = d.source.empty() ? "scatter diagram" : d.source;
  if (d.hs.empty() || d.tp.empty()) throw InputError(where + ": the scatter diagram needs at least one Hs and one Tp class");
  if (d.probability.size() != d.hs.size()) {
    throw InputError(where + ": the scatter diagram has " + std::to_string(d.probability.size()) + " rows of probabilities for " +
                     std::to_string(d.hs.size()) + " Hs classes");
  }
  double sum = 0;
  for (std::size_t i = 0; i < d.hs.size(); ++i) {
    if (!(d.hs[i] >= 0) || !std::isfinite(d.hs[i])) throw InputError(where + ": Hs class " + number(d.hs[i]) + " must be >= 0");
    if (d.probability[i].size() != d.tp.size()) {
      throw InputError(where + ": the row of Hs = " + number(d.hs[i]) + " has " + std::to_string(d.probability[i].size()) +
                       " probabilities for " + std::to_string(d.tp.size()) + " Tp classes");
    }
    for (std::size_t j = 0; j < d.tp.size(); ++j) {
      const double p = d.probability[i][j];
      if (!(p >= 0) || !std::isfinite(p)) {
        throw InputError(where + ": the probability of Hs = " + number(d.hs[i]) + " m, Tp = " + number(d.tp[j]) + " s must be >= 0");
      }
      sum += p;
    }
  }
  for (double t : d.tp) {
    if (!(t > 0) || !std::isfinite(t)) throw InputError(where + ": Tp class " + number(t) + " must be > 0");
  }
  if (std::abs(sum - 1) > 1e-6) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.9g", sum);
    throw InputError(where + ": the scatter diagram's probabilities sum to " + buffer + ", not 1 (within 1e-6)");
  }
}

std::vector<SeaState> sea_states(const ScatterDiagram& d) {
  check_scatter_diagram(d);
  std::vector<SeaState> out;
  for (std::size_t i = 0; i < d.hs.size(); ++i) {
    for (std::size_t j = 0; j < d.tp.size(); ++j) {
      if (!(d.probability[i][j] > 0) || !(d.hs[i] > 0)) continue;
      SeaState s = d.base;
      s.hs = d.hs[i];
      s.tp = d.tp[j];
      s.probability = d.probability[i][j];
      s.name = "hs" + number(d.hs[i]) + "_tp" + number(d.tp[j]);
      out.push_back(s);
    }
  }
  return out;
}

const char* spectrum_name(SpectrumKind kind) {
  switch (kind) {
    case SpectrumKind::pierson_moskowitz: return "pierson_moskowitz";
    case SpectrumKind::jonswap: return "jonswap";
    case SpectrumKind::torsethaugen: return "torsethaugen";
  }
  return "unknown";
}

}  // namespace tethys::motion
