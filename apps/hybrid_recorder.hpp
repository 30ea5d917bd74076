// The hybrid step inside `tethys solve MODEL.yaml` and `tethys analyse`: each solved frequency is
// lumped per member (and segment) while its panel potentials are still there, the Morison-only
// members' inertia is added, and the member files are appended at once (io/member_writers.hpp).
#pragma once

#include "bem/results.hpp"
#include "hybrid/assembly.hpp"
#include "hybrid/member_axes.hpp"
#include "io/member_writers.hpp"
#include "io/netcdf_writer.hpp"
#include "mesher/spaceframe_mesher.hpp"

#include <filesystem>
#include <memory>
#include <vector>

namespace tethys::cli {

class HybridRecorder final {
 public:
  /// `meshed`: the mesh given to the solver (lids included); `out`: where members_*.csv go;
  /// `append`: keep what an interrupted run wrote there (--resume).
  HybridRecorder(const SpaceFrameMesh& meshed, const bem::Environment& environment, const Vec3& reference_point,
                 const std::vector<double>& heading_deg, const std::filesystem::path& out, bool append);
  /// The FrequencyHook of solve_mesh: lumps `result` and writes its lines.
  void operator()(const bem::FrequencyResult& result);
  [[nodiscard]] const hybrid::MemberDatabase& database() const { return database_; }
  [[nodiscard]] const std::vector<hybrid::MemberAxis>& axes() const { return axes_; }
  /// Every frequency's groups, Morison forms and moment corrections as written to the CSVs, for
  /// NAME.nc (io::write_netcdf); the frequencies of this run only (not those of an earlier run
  /// that --resume continues).
  [[nodiscard]] const io::NetCdfMembers& netcdf_members() const { return netcdf_members_; }
  /// The member files written.
  [[nodiscard]] std::vector<std::filesystem::path> paths() const { return writer_->paths(); }

 private:
  const SpaceFrameMesh& meshed_;
  bem::Environment environment_;
  Vec3 reference_point_;
  std::vector<hybrid::MemberAxis> axes_;
  hybrid::MemberDatabase database_;
  io::NetCdfMembers netcdf_members_;
  std::unique_ptr<io::MemberWriter> writer_;
};

}  // namespace tethys::cli
