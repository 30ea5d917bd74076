#include "hybrid/assembly.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tethys::hybrid {

const MemberFrequencyShares* MemberDatabase::at(double omega) const {
  for (const MemberFrequencyShares& f : frequencies) {
    if (std::abs(f.omega - omega) <= 1e-9 * std::abs(omega)) return &f;
  }
  return nullptr;
}

bem::HydroDatabase assemble_from_members(const bem::HydroDatabase& panels, const MemberDatabase& members,
                                         const std::map<int, double>& excitation_factors) {
  if (members.heading_deg != panels.heading_deg) {
    throw std::invalid_argument("assemble_from_members: the member shares were computed for other headings");
  }
  bem::HydroDatabase out = panels;
  for (bem::FrequencyResult& result : out.frequencies) {
    const MemberFrequencyShares* shares = members.at(result.omega);
    if (!shares) {
      throw std::invalid_argument("assemble_from_members: no member shares at omega = " + std::to_string(result.omega) +
                                  " rad/s");
    }
    result.added_mass.setZero();
    result.radiation_damping.setZero();
    result.excitation_diffraction.assign(members.heading_deg.size(), Vec6c::Zero());
    for (const MemberShare& g : shares->groups) {
      const auto found = excitation_factors.find(g.member);
      const double factor = found == excitation_factors.end() ? 1.0 : found->second;
      result.added_mass += g.added_mass;
      result.radiation_damping += g.radiation_damping;
      for (std::size_t b = 0; b < g.excitation.size(); ++b) result.excitation_diffraction[b] += factor * g.excitation[b];
    }
  }
  return out;
}

}  // namespace tethys::hybrid
