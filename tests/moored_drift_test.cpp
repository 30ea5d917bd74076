// `tethys analyse` recomputes the mean drift with the motions its motion stage found
// (apps/moored_drift). For a freely floating column without drag or tethers, with the mass equal
// to the displacement, those motions are the freely floating body's, so analyse's NAME.8/.9 must
// equal what `tethys solve --cog` writes from bem's own free-floating RAOs (an independent path:
// bem/free_floating against motion/rao), and its NAME_fixed.8/.9 the fixed body's exactly.
#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using tethys::testing::file_bytes;
using tethys::testing::run_binary;

std::vector<std::vector<double>> numbers(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::vector<double> row;
    for (double v; cells >> v;) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

std::string column_model(const std::string& mass) {
  return "name: column\n"
         "environment: {rho: 1025, g: 9.80665}\n"
         "joints:\n"
         "  - {id: keel, x: 0, y: 0, z: -1.5}\n"
         "  - {id: top,  x: 0, y: 0, z: 0.1}\n"
         "members:\n"
         "  - id: 1\n"
         "    name: column\n"
         "    joints: [keel, top]\n"
         "    section: {shape: circular, diameter: 1.5}\n"
         "    ends: [closed, open]\n"
         "    panelling: {circumferential: 12, target_length: 0.5, surface_length: 0.3, growth: 1.3}\n"
         "mass:\n"
         "  mass: " +
         mass +
         "\n"
         "  centre_of_gravity: [0, 0, -0.7]\n"
         "  radii_of_gyration: [0.46188, 0.46188, 0.7]\n"
         "solve:\n"
         "  omega: [0.8, 1.6, 2.4]\n"
         "  headings_deg: [0, 30]\n";
}

TEST(MooredDrift, FreelyFloatingColumnMatchesTheSolversFreeFloatingDrift) {
  const fs::path dir = fs::temp_directory_path() / ("tethys_moored_drift_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "probe.yaml") << column_model("1000");
  const auto solve = run_binary({"solve", (dir / "probe.yaml").string(), "--out", (dir / "solve").string(), "--cog",
                                 "0,0,-0.7", "--gyration", "0.46188,0.46188,0.7", "--threads", "1"});
  ASSERT_EQ(solve.exit_status, 0) << solve.error;
  // The solver's floating body has the mass ρV of the mesh; give the model the same.
  const std::string said = "mass rho V = ";
  const std::size_t at = solve.error.find(said);
  ASSERT_NE(at, std::string::npos) << solve.error;
  const std::string mass = solve.error.substr(at + said.size(), solve.error.find(' ', at + said.size()) - at - said.size());
  std::ofstream(dir / "column.yaml") << column_model(mass);
  const auto analyse = run_binary({"analyse", (dir / "column.yaml").string(), "--out", (dir / "analyse").string(),
                                   "--threads", "1"});
  ASSERT_EQ(analyse.exit_status, 0) << analyse.error;
  EXPECT_NE(analyse.error.find("mean drift with the analysed motions at 3 frequencies"), std::string::npos)
      << analyse.error;

  // The body held fixed: the same numbers both ways.
  EXPECT_EQ(file_bytes(dir / "analyse" / "column_fixed.8"), file_bytes(dir / "solve" / "column_fixed.8"));
  EXPECT_EQ(file_bytes(dir / "analyse" / "column_fixed.9"), file_bytes(dir / "solve" / "column_fixed.9"));
  // Floating: the RAOs of two solvers of the same equations (mass given to 6 digits, so the static
  // offset is 1e-6 m): within 1e-4 of each entry, entries above 1e-6 of the largest. Measured 2e-5.
  for (const char* extension : {".8", ".9"}) {
    const auto a = numbers(dir / "analyse" / (std::string("column") + extension));
    const auto s = numbers(dir / "solve" / (std::string("column") + extension));
    ASSERT_EQ(a.size(), s.size()) << extension;
    ASSERT_EQ(a.size(), 3u * 2u * (extension == std::string(".8") ? 3u : 6u));
    double largest = 0;
    for (const auto& row : s) largest = std::max(largest, std::abs(row.at(6)));
    int compared = 0;
    for (std::size_t r = 0; r < a.size(); ++r) {
      ASSERT_EQ(a[r].size(), 8u);
      EXPECT_EQ(a[r][0], s[r][0]);  // period
      EXPECT_EQ(a[r][3], s[r][3]);  // mode
      if (std::abs(s[r][6]) < 1e-6 * largest) continue;
      EXPECT_NEAR(a[r][6], s[r][6], 1e-4 * std::abs(s[r][6])) << extension << " row " << r;
      ++compared;
    }
    EXPECT_GE(compared, 6) << extension;
    // And not the fixed body's: the motions matter (surge drift at the shortest period).
    const auto fixed = numbers(dir / "analyse" / (std::string("column_fixed") + extension));
    double differs = 0;
    for (std::size_t r = 0; r < a.size(); ++r) differs = std::max(differs, std::abs(a[r][6] - fixed[r][6]) / largest);
    EXPECT_GT(differs, 0.01) << extension;
  }
  fs::remove_all(dir);
}

}  // namespace
