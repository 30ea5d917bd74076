// What `tethys mesh` writes: GDF (read back), panel_members.csv, members.csv, VTK PolyData, the
// quality report, assimp exports; and the command itself on the bundled models and bad input.
#include "io/mesh_readers.hpp"
#include "io/mesh_writers.hpp"
#include "io/model_reader.hpp"
#include "mesher/mesh_checks.hpp"
#include "mesher/spaceframe_mesher.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

namespace tethys {
namespace {

namespace fs = std::filesystem;
using std::numbers::pi;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tethys_mesher_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string model_path(const std::string& name) { return std::string(TETHYS_SOURCE_DIR) + "/meshes/" + name + ".yaml"; }

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t count_of(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (auto at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(MesherOutputs, FilesAgreeWithTheMesh) {
  const SpaceFrameMesh result = mesh_space_frame(io::read_model(model_path("cylinder")));
  const fs::path dir = scratch("outputs");
  const std::vector<std::string> written = io::write_mesher_outputs(result, dir.string(), "stl");
  for (const std::string& path : written) EXPECT_TRUE(fs::exists(path)) << path;
  const std::size_t hull = static_cast<std::size_t>(result.quality.hull_panels);
  const std::size_t lid = static_cast<std::size_t>(result.quality.lid_panels);

  // The GDFs read back to the same panels and volume.
  const io::MeshFile gdf = io::read_gdf((dir / "cylinder.gdf").string());
  ASSERT_EQ(gdf.mesh.size(), hull);
  EXPECT_NEAR(divergence_volumes(gdf.mesh).z() / result.quality.volume_estimates.z(), 1.0, 1e-8) << "%.9g precision";
  EXPECT_EQ(io::read_gdf((dir / "cylinder_lid.gdf").string()).mesh.size(), lid);

  const std::vector<std::string> panels = lines_of(dir / "panel_members.csv");
  ASSERT_EQ(panels.size(), 1 + hull + lid);
  EXPECT_EQ(panels[0], "panel,member,is_lid,file_index,x,y,z,area");
  EXPECT_EQ(panels[1].rfind("1,1,", 0), 0u) << panels[1];

  const std::vector<std::string> members = lines_of(dir / "members.csv");
  ASSERT_EQ(members.size(), 2u);
  EXPECT_EQ(members[0].rfind("member,name,kind,mirror_of,hull_panels,lid_panels,wetted_area,displaced_volume", 0), 0u);
  EXPECT_EQ(members[1].rfind("1,cylinder,panelled,0," + std::to_string(hull) + "," + std::to_string(lid) + ",", 0), 0u)
      << members[1];

  std::ifstream vtp_in(dir / "cylinder.vtp");
  const std::string vtp((std::istreambuf_iterator<char>(vtp_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(vtp.find("NumberOfPolys=\"" + std::to_string(hull + lid) + "\""), std::string::npos);
  EXPECT_EQ(count_of(vtp, "Name=\"member\""), 1u);
  EXPECT_EQ(count_of(vtp, "Name=\"kind\""), 1u);

  const std::vector<std::string> report = lines_of(dir / "cylinder_quality.txt");
  ASSERT_FALSE(report.empty());
  EXPECT_NE(report[1].find("panels: " + std::to_string(hull) + " hull"), std::string::npos) << report[1];

  // The STL through assimp reads back (welded) to the same wetted surface, triangulated.
  const io::MeshFile stl = io::read_triangle_mesh((dir / "cylinder.stl").string());
  double area = 0, expected = 0;
  for (const Panel& p : stl.mesh.panels) area += p.area;
  for (const Panel& p : result.mesh.panels) expected += p.area;
  EXPECT_NEAR(area / expected, 1.0, 1e-6) << "STL stores floats";
}

struct RunResult {
  int status{-1};
  std::string output;  ///< standard error
};

RunResult run_tethys(const std::string& args) {
  const std::string command = std::string("'") + TETHYS_BINARY + "' " + args + " 2>&1 >/dev/null";
  RunResult run;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) run.output.append(buffer, n);
  const int raw = pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

TEST(MesherCommand, BundledModelsMesh) {
  for (const char* name : {"issc_tlp", "cylinder", "hemisphere"}) {
    const fs::path dir = scratch(std::string("command_") + name);
    const RunResult run = run_tethys("mesh '" + model_path(name) + "' --out '" + dir.string() + "'");
    EXPECT_EQ(run.status, 0) << run.output;
    EXPECT_NE(run.output.find("tethys: mesh " + std::string(name) + ": "), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("warning"), std::string::npos) << run.output;
    for (const std::string& file : {std::string(name) + ".gdf", std::string(name) + "_lid.gdf", std::string("panel_members.csv"),
                                   std::string("members.csv"), std::string(name) + ".vtp", std::string(name) + "_quality.txt"}) {
      EXPECT_TRUE(fs::exists(dir / file)) << name << ": " << file;
    }
  }
}

TEST(MesherCommand, BadInputGivesOneLine) {
  const fs::path dir = scratch("command_bad");
  const fs::path model = dir / "bad.yaml";
  std::ofstream(model) << "joints:\n  - {id: a, x: 0, y: 0, z: -5}\n  - {id: b, x: 0, y: 0, z: 5}\n"
                          "members:\n  - {id: 1, joints: [a, c], section: {shape: circular, diameter: 2}}\n";
  const std::vector<std::string> bad{"mesh '" + model.string() + "' --out '" + dir.string() + "'",
                                     "mesh '" + model.string() + "'", "mesh --out d", "mesh a.yaml --out d --format dxf",
                                     "mesh a.yaml --out d --fromat stl"};
  for (const std::string& args : bad) {
    const RunResult run = run_tethys(args);
    EXPECT_EQ(run.status, 2) << args << "\n" << run.output;
    EXPECT_EQ(run.output.rfind("tethys: ", 0), 0u) << run.output;
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << args << ":\n" << run.output;
  }
  EXPECT_NE(run_tethys("mesh '" + model.string() + "' --out d").output.find("bad.yaml:5: member 1: joint 'c' is not defined"),
            std::string::npos);
  EXPECT_EQ(run_tethys("mesh --help").status, 0);
  // A foreign mesh: the bundled hemisphere GDF given to the cone stack of meshes/hemisphere.yaml.
  const fs::path foreign = dir / "foreign";
  const RunResult assigned = run_tethys("mesh '" + model_path("hemisphere") + "' --mesh '" + std::string(TETHYS_SOURCE_DIR) +
                                        "/meshes/hemisphere.gdf' --out '" + foreign.string() + "'");
  EXPECT_EQ(assigned.status, 0) << assigned.output;
  EXPECT_EQ(assigned.output.find("warning"), std::string::npos) << assigned.output;
  EXPECT_EQ(lines_of(foreign / "panel_members.csv").size(), 1u + 1024u);
  EXPECT_EQ(run_tethys("help mesh").status, 0);
}

TEST(MesherModels, HemisphereOfConesConvergesToTheSphere) {
  const SpaceFrameMesh result = mesh_space_frame(io::read_model(model_path("hemisphere")));
  const double exact = 2.0 / 3.0 * pi;
  const double error = result.quality.volume_estimates.z() / exact - 1;
  std::printf("hemisphere of 16 cones: %d hull + %d lid panels, volume %.6f (2/3 pi %.6f, %+.3f%%)\n",
              result.quality.hull_panels, result.quality.lid_panels, result.quality.volume_estimates.z(), exact,
              100 * error);
  // 16 frusta between latitudes 5.6 degrees apart: the chords miss O(h^2) of the sphere, -0.24%
  // measured (-0.96% with 8 bands: a quarter, as O(h^2) says).
  EXPECT_LT(std::abs(error), 0.004);
  EXPECT_LT(error, 0.0) << "frusta between points on the sphere lie inside it";
  EXPECT_EQ(result.quality.open_edges, 0);
  EXPECT_NEAR(result.quality.waterplane_area / pi, 1.0, 1e-9);
}

}  // namespace
}  // namespace tethys
