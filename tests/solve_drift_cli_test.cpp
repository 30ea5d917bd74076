// `tethys solve` end to end for the drift and field-point outputs: a small floating hemisphere
// with --cog and --field-points writes NAME.8/.9 (floating), NAME_fixed.8/.9, NAME.6p/.5p and the
// wave-drift damping, with values that read back; a field point inside the body is refused in one
// line with exit status 2.
#include "io/gdf_writer.hpp"
#include "io/wamit_drift_reader.hpp"
#include "mesher/primitive_shapes.hpp"
#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using namespace tethys;
namespace fs = std::filesystem;

fs::path prepare(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tethys_solve_drift_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  io::write_gdf(make_floating_hemisphere(1.0, 6, 16), (dir / "hemi.gdf").string());
  return dir;
}

int count_lines(const fs::path& file) {
  std::ifstream in(file);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(SolveDriftCli, FloatingBodyWritesDriftAndFieldPointFiles) {
  const fs::path dir = prepare("ok");
  std::ofstream(dir / "points.csv") << "x,y,z\n3,0,0\n0,3,-0.5\n";
  const auto run = tethys::testing::run_binary({"solve", "--mesh", (dir / "hemi.gdf").string(), "--out", (dir / "out").string(),
                                        "--omega", "2.0,2.5,3.0", "--heading", "0,90", "--cog", "0,0,-0.3", "--gyration",
                                        "0.35,0.35,0.35", "--field-points", (dir / "points.csv").string(), "--threads", "1"},
                                       {}, 120);
  ASSERT_TRUE(run.exited()) << run.how();
  ASSERT_EQ(run.exit_status, 0) << run.error;
  EXPECT_NE(run.error.find("freely floating hydrostatic-equilibrium body"), std::string::npos) << run.error;
  const fs::path out = dir / "out";
  // 3 periods × 2 headings × 3 (momentum) or 6 (pressure) modes; one z = 0 point, one below.
  EXPECT_EQ(count_lines(out / "hemi.8"), 3 * 2 * 3);
  EXPECT_EQ(count_lines(out / "hemi.9"), 3 * 2 * 6);
  EXPECT_EQ(count_lines(out / "hemi_fixed.8"), 3 * 2 * 3);
  EXPECT_EQ(count_lines(out / "hemi.6p"), 3 * 2);
  EXPECT_EQ(count_lines(out / "hemi.5p"), 3 * 2);
  EXPECT_EQ(count_lines(out / "hemi_drift_damping.csv"), 1 + 3 * 2 * 3 * 2);
  const io::WamitMeanDrift m = io::read_wamit_mean_drift(out / "hemi.8", {});
  ASSERT_EQ(m.omega.size(), 3u);
  ASSERT_EQ(m.heading_deg.size(), 2u);
  // Head seas push along +x, beam seas along +y (a hemisphere: the drift follows the waves).
  EXPECT_GT(m.drift[2][0](0), 0);
  EXPECT_GT(m.drift[2][1](1), 0);
  fs::remove_all(dir);
}

TEST(SolveDriftCli, FieldPointInsideTheBodyIsRefused) {
  const fs::path dir = prepare("inside");
  std::ofstream(dir / "points.csv") << "x,y,z\n3,0,0\n0.1,0.1,-0.3\n";
  const auto run = tethys::testing::run_binary({"solve", "--mesh", (dir / "hemi.gdf").string(), "--out", (dir / "out").string(),
                                        "--omega", "2.0", "--field-points", (dir / "points.csv").string(), "--threads", "1"},
                                       {}, 60);
  ASSERT_TRUE(run.exited()) << run.how();
  EXPECT_EQ(run.exit_status, 2) << run.error;
  EXPECT_NE(run.error.find("field point 2 is inside the body"), std::string::npos) << run.error;
  fs::remove_all(dir);
}

}  // namespace
