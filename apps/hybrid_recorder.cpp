#include "apps/hybrid_recorder.hpp"

#include "hybrid/member_shares.hpp"
#include "hybrid/model_axes.hpp"
#include "hybrid/morison_form.hpp"
#include "hybrid/morison_members.hpp"

#include <algorithm>

namespace tethys::cli {

HybridRecorder::HybridRecorder(const SpaceFrameMesh& meshed, const bem::Environment& environment,
                               const Vec3& reference_point, const std::vector<double>& heading_deg,
                               const std::filesystem::path& out, bool append)
    : meshed_(meshed), environment_(environment), reference_point_(reference_point), axes_(hybrid::member_axes(meshed)) {
  database_.heading_deg = heading_deg;
  netcdf_members_.axes = axes_;
  writer_ = std::make_unique<io::MemberWriter>(out, heading_deg, append);
}

void HybridRecorder::operator()(const bem::FrequencyResult& result) {
  hybrid::MemberFrequencyShares shares = hybrid::lump_by_member(meshed_.mesh, result, environment_, reference_point_,
                                                                database_.heading_deg, axes_);
  for (hybrid::MemberShare& s : hybrid::morison_member_shares(axes_, result.omega, result.wavenumber, environment_,
                                                              reference_point_, database_.heading_deg)) {
    shares.groups.push_back(std::move(s));
  }
  std::stable_sort(shares.groups.begin(), shares.groups.end(), [](const hybrid::MemberShare& a, const hybrid::MemberShare& b) {
    return a.member != b.member ? a.member < b.member : a.segment < b.segment;
  });
  const auto forms = hybrid::morison_forms(shares, axes_, environment_, database_.heading_deg);
  const auto corrections = hybrid::moment_corrections(shares, axes_, environment_, reference_point_);
  writer_->write(shares, forms, corrections);
  netcdf_members_.frequencies.push_back({shares, forms, corrections});
  database_.frequencies.push_back(std::move(shares));
}

}  // namespace tethys::cli
