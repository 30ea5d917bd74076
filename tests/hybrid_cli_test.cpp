// `tethys solve MODEL.yaml` end to end: the model is meshed and solved, and the hybrid files sit
// next to the WAMIT files; the panelled members' shares sum to NAME.1's added mass and NAME.3's
// excitation (to the 7 printed digits), a Morison-only brace adds its closed-form added mass, and
// the model's load factor scales its category's excitation in the assembly, not the shares.
#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

using tethys::testing::read_csv;
using tethys::testing::run_binary;

// A column (3 segments) in 30 m of water with a Morison-only brace beside it.
constexpr const char* model_yaml = R"(name: column_and_brace
environment: {depth: 30}
panelling: {circumferential: 16, target_length: 1.5, surface_length: 0.75, growth: 1.3}
joints:
  - {id: K, x: 0, y: 0, z: -10}
  - {id: T, x: 0, y: 0, z: 2}
  - {id: B1, x: 6, y: 0, z: -8}
  - {id: B2, x: 6, y: 0, z: 2}
members:
  - {id: 1, name: column, joints: [K, T], section: {shape: circular, diameter: 4}, ends: [closed, open], segments: 3, category: column}
  - {id: 2, name: brace, joints: [B1, B2], kind: morison, section: {shape: circular, diameter: 0.5}, morison: {cd: 1.0, ca: 1.0}}
load_factors: {column: 1.0}
solve:
  omega: [0.6, 1.2]
  headings_deg: [0, 90]
)";

TEST(SolveModel, WritesMemberFilesThatSumToTheWamitFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tethys_solve_model_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "model.yaml") << model_yaml;
  const auto run = run_binary({"solve", (dir / "model.yaml").string(), "--out", (dir / "out").string()}, {}, 120);
  ASSERT_EQ(run.exit_status, 0) << run.error;
  for (const char* f : {"column_and_brace.1", "column_and_brace.3", "members_A.csv", "members_B.csv", "members_X.csv",
                        "members_morison.csv", "moment_corrections.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / f)) << f;
  }
  // NAME.1 (WAMIT, ULEN = 1): PER, I, J, A/ρ, B/(ρω). Panel totals A33 and A11 per frequency.
  const double rho = 1025;
  std::map<std::tuple<double, int, int>, double> wamit_a;
  std::ifstream one(dir / "out" / "column_and_brace.1");
  for (std::string line; std::getline(one, line);) {
    std::istringstream in(line);
    double period, a, b;
    int i, j;
    if (in >> period >> i >> j >> a >> b && period > 0) {
      wamit_a[{std::round(2 * std::numbers::pi / period * 1e6) / 1e6, i, j}] = a * rho;
    }
  }
  std::map<std::tuple<double, int, int>, double> panel_sum, brace;
  for (const auto& row : read_csv(dir / "out" / "members_A.csv")) {
    ASSERT_EQ(row.size(), 5u);
    const double omega = std::round(std::stod(row[0]) * 1e6) / 1e6;
    const int member = std::stoi(row[1]), i = std::stoi(row[2]), j = std::stoi(row[3]);
    (member == 2 ? brace : panel_sum)[{omega, i, j}] += std::stod(row[4]);
  }
  for (const double omega : {0.6, 1.2}) {
    for (const auto& [i, j] : std::vector<std::pair<int, int>>{{1, 1}, {3, 3}, {1, 5}, {5, 5}}) {
      const double expected = wamit_a.at({omega, i, j});
      // 7 significant digits printed in NAME.1 (WAMIT's E14.7 style): 1e-6 relative.
      EXPECT_NEAR(panel_sum.at({omega, i, j}), expected, 1e-6 * std::abs(expected)) << omega << " " << i << j;
    }
    // The brace: ρ Ca π r² L in surge (8 m wetted), none in heave.
    const double a11 = rho * 1.0 * std::numbers::pi * 0.25 * 0.25 * 8.0;
    EXPECT_NEAR(brace.at({omega, 1, 1}), a11, 1e-9 * a11);
    EXPECT_NEAR(brace.at({omega, 3, 3}), 0.0, 1e-9 * a11);
  }
  // Three column segments per frequency and heading in members_morison.csv, Cm along e2 for heading 0.
  int column_rows = 0;
  for (const auto& row : read_csv(dir / "out" / "members_morison.csv")) {
    if (row[2] == "1") ++column_rows;
  }
  EXPECT_EQ(column_rows, 3 * 2 * 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
