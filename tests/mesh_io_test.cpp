// Mesh file readers and the GDF writer: round trips, symmetry expansion, the NEMOH and assimp
// paths on small closed bodies, and located one-line errors for every malformed input.
#include "io/gdf_writer.hpp"
#include "io/mesh_readers.hpp"

#include "mesher/errors.hpp"
#include "mesher/mesh_checks.hpp"
#include "mesher/primitive_shapes.hpp"

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>
#include <unistd.h>

namespace tethys::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// %.9g keeps 9 significant digits: a written coordinate moves by at most half a unit in the 9th
// digit, 5e-9 of its magnitude (leading digit 1).
constexpr double kGdfRounding = 5e-9;

// Each test writes into its own directory under the system temp dir (tests run in parallel).
class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("tethys_mesh_io_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// The message of the InputError that read_mesh throws ("" if none).
std::string read_error(const std::string& path) {
  try {
    (void)read_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Unit cube corners, index x + 2y + 4z, and its faces counter-clockwise seen from outside.
std::array<Vec3, 8> cube_corners(const Vec3& lo, const Vec3& hi) {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i) c[i] = Vec3(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return c;
}
// bottom (-z), top (+z), x = lo (-x), x = hi (+x), y = lo (-y), y = hi (+y)
constexpr std::array<std::array<int, 4>, 6> kCubeFaces{
    {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}}};

std::string gdf_text(const std::string& header, const std::string& npan, const std::string& body) {
  return header + "\n1 9.80665\n0 0\n" + npan + "\n" + body;
}

// Full-precision x y z text.
std::string xyz(const Vec3& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << ' ' << v.y() << ' ' << v.z();
  return s.str();
}

TEST_F(MeshIo, GdfRoundTripKeepsPanels) {
  const double radius = 1.5;
  const PanelMesh hemi = make_floating_hemisphere(radius, 6, 20);
  const std::string file = path("hemi_round.gdf");
  write_gdf(hemi, file, 2.0, 9.81);
  const MeshFile back = read_gdf(file);
  EXPECT_EQ(back.mesh.name, "hemi_round");
  EXPECT_EQ(back.ulen, 2.0);
  EXPECT_EQ(back.gravity, 9.81);
  EXPECT_FALSE(back.isx || back.isy || back.mesh.symmetric_about_xz || back.mesh.symmetric_about_yz);
  ASSERT_EQ(back.mesh.size(), hemi.size());
  for (std::size_t i = 0; i < hemi.size(); ++i) {
    const Panel& a = hemi.panels[i];
    const Panel& b = back.mesh.panels[i];
    ASSERT_EQ(a.vertex_count, b.vertex_count) << "panel " << i + 1;
    for (int k = 0; k < a.vertex_count; ++k) {
      EXPECT_LT((a.vertices[k] - b.vertices[k]).norm(), std::sqrt(3.0) * kGdfRounding * radius)
          << "panel " << i + 1 << " vertex " << k;
    }
    // Vertices move by at most kGdfRounding * radius per coordinate; the area by at most the
    // perimeter (< 4 diameters) times that.
    EXPECT_NEAR(a.area, b.area, 4 * a.diameter * kGdfRounding * radius) << "panel " << i + 1;
  }
}

TEST_F(MeshIo, GdfQuarterBoxExpandsToFullBox) {
  // The x >= 0, y >= 0 quarter of a box with ISX = ISY = 1 must give the full box: 4 times the
  // panels, the full volume, and the symmetry flags.
  const PanelMesh box = make_box(4.0, 2.0, 1.0, 4, 4, 2);
  PanelMesh quarter;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const Vec3& c = box.panels[i].centroid;
    if (c.x() > 0 && c.y() > 0) quarter.add(box.panels[i]);
  }
  std::ostringstream body;
  for (const Panel& p : quarter.panels) {
    for (int k = 0; k < 4; ++k) body << xyz(p.vertices[k]) << '\n';
  }
  const std::string file = write("quarter.gdf", "quarter box\n1 9.80665\n1 1\n" + std::to_string(quarter.size()) +
                                                    "\n" + body.str());
  const MeshFile read = read_gdf(file);
  EXPECT_TRUE(read.isx && read.isy);
  EXPECT_TRUE(read.mesh.symmetric_about_yz && read.mesh.symmetric_about_xz);
  EXPECT_EQ(read.mesh.size(), box.size());
  EXPECT_EQ(read.mesh.size(), 4 * quarter.size());
  const Vec3 v = divergence_volumes(read.mesh);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], 8.0, 1e-12 * 8.0) << "estimate " << k;
  EXPECT_TRUE(check_mesh(read.mesh).empty());
}

TEST_F(MeshIo, GdfIsyOnlyMirrorsAboutXz) {
  const PanelMesh box = make_box(2.0, 2.0, 1.0, 2, 2, 1);
  std::ostringstream body;
  std::size_t n = 0;
  for (const Panel& p : box.panels) {
    if (p.centroid.y() <= 0) continue;
    ++n;
    for (int k = 0; k < 4; ++k) body << xyz(p.vertices[k]) << '\n';
  }
  const MeshFile read = read_gdf(write("half.gdf", "half\n1 9.80665\n0 1\n" + std::to_string(n) + "\n" + body.str()));
  EXPECT_TRUE(read.mesh.symmetric_about_xz);
  EXPECT_FALSE(read.mesh.symmetric_about_yz);
  EXPECT_EQ(read.mesh.size(), 2 * n);
  EXPECT_NEAR(divergence_volumes(read.mesh).z(), 4.0, 1e-12 * 4.0);
}

TEST_F(MeshIo, GdfNumbersInAnyLayoutAndTriangles) {
  // Panel 1 on one line, panel 2 (a triangle, repeated last vertex) spread over three lines, with
  // a Fortran D exponent and a comma separator.
  const std::string file = write("layout.gdf", gdf_text("two panels", "2",
                                                        "0 0 -1  1 0 -1  1 1 -1  0 1 -1\n"
                                                        "0 0 -2 1.0D+00 0\n-2, 0 1 -2\n0 1 -2\n"));
  const MeshFile read = read_gdf(file);
  ASSERT_EQ(read.mesh.size(), 2u);
  EXPECT_EQ(read.mesh.panels[0].vertex_count, 4);
  EXPECT_EQ(read.mesh.panels[1].vertex_count, 3);
  EXPECT_NEAR(read.mesh.panels[1].area, 0.5, 1e-15);
}

TEST_F(MeshIo, BundledHemisphereIsAValidMesh) {
  // meshes/hemisphere.gdf: radius 1 m, 16 x 64 panels; the inscribed-polyhedron volume deficit
  // at this mesh is 0.40%, so 1% bounds it.
  const MeshFile read = read_mesh(std::string(TETHYS_SOURCE_DIR) + "/meshes/hemisphere.gdf");
  EXPECT_EQ(read.mesh.name, "hemisphere");
  EXPECT_EQ(read.mesh.size(), 1024u);
  EXPECT_TRUE(check_mesh(read.mesh).empty());
  EXPECT_NEAR(divergence_volumes(read.mesh).z() / (2.0 / 3.0 * std::numbers::pi), 1.0, 0.01);
}

TEST_F(MeshIo, NemohCube) {
  // Unit cube z in [-1, 0], open at the waterline; vertices in the same order as GDF, so the
  // displaced volume must come out +1 m^3 (a reversed order would give -1).
  const auto c = cube_corners(Vec3(-0.5, -0.5, -1), Vec3(0.5, 0.5, 0));
  std::ostringstream text;
  text << "2 0\n";
  for (int i = 0; i < 8; ++i) text << i + 1 << ' ' << xyz(c[i]) << '\n';
  text << "0 0. 0. 0.\n";
  for (std::size_t f = 0; f < kCubeFaces.size(); ++f) {
    if (f == 1) continue;  // no top face: the body is cut by z = 0
    for (int i : kCubeFaces[f]) text << i + 1 << ' ';
    text << '\n';
  }
  text << "0 0 0 0\n";
  const MeshFile read = read_mesh(write("cube.dat", text.str()));
  EXPECT_EQ(read.mesh.name, "cube");
  EXPECT_EQ(read.mesh.size(), 5u);
  const Vec3 v = divergence_volumes(read.mesh);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], 1.0, 1e-14) << "estimate " << k;
  EXPECT_TRUE(check_mesh(read.mesh).empty());
}

TEST_F(MeshIo, NemohSymmetricHalfExpands) {
  // ISYM = 1: the y >= 0 half (no face on y = 0) mirrored about y = 0 gives the full open cube.
  const auto c = cube_corners(Vec3(-0.5, 0, -1), Vec3(0.5, 0.5, 0));
  std::ostringstream text;
  text << "2 1\n";
  for (int i = 0; i < 8; ++i) text << i + 1 << ' ' << xyz(c[i]) << '\n';
  text << "0 0 0 0\n";
  for (std::size_t f : {0u, 2u, 3u, 5u}) {
    for (int i : kCubeFaces[f]) text << i + 1 << ' ';
    text << '\n';
  }
  text << "0 0 0 0\n";
  const MeshFile read = read_nemoh(write("half_cube.dat", text.str()));
  EXPECT_TRUE(read.isy && read.mesh.symmetric_about_xz && !read.mesh.symmetric_about_yz);
  EXPECT_EQ(read.mesh.size(), 8u);
  EXPECT_NEAR(divergence_volumes(read.mesh).z(), 1.0, 1e-14);
  EXPECT_TRUE(check_mesh(read.mesh).empty());
}

// A closed cube z in [-2, -1] as 12 triangles.
std::vector<std::array<Vec3, 3>> cube_triangles() {
  const auto c = cube_corners(Vec3(-0.5, -0.5, -2), Vec3(0.5, 0.5, -1));
  std::vector<std::array<Vec3, 3>> t;
  for (const auto& f : kCubeFaces) {
    t.push_back({c[f[0]], c[f[1]], c[f[2]]});
    t.push_back({c[f[0]], c[f[2]], c[f[3]]});
  }
  return t;
}

void expect_unit_cube(const MeshFile& read, std::size_t panels) {
  EXPECT_EQ(read.mesh.size(), panels);
  const Vec3 v = divergence_volumes(read.mesh);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], 1.0, 1e-6) << "estimate " << k;  // float coordinates
  EXPECT_TRUE(check_mesh(read.mesh).empty());
  // Welded: the panels use exactly the 8 corners.
  std::set<std::tuple<double, double, double>> distinct;
  for (const Panel& p : read.mesh.panels) {
    for (int k = 0; k < p.vertex_count; ++k) distinct.insert({p.vertices[k].x(), p.vertices[k].y(), p.vertices[k].z()});
  }
  EXPECT_EQ(distinct.size(), 8u);
}

TEST_F(MeshIo, StlCubeThroughAssimp) {
  // ASCII STL: every facet lists its own copies of the vertices (unwelded).
  std::ostringstream text;
  text << "solid cube\n";
  for (const auto& t : cube_triangles()) {
    const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
    text << " facet normal " << xyz(n) << "\n  outer loop\n";
    for (const Vec3& v : t) text << "   vertex " << xyz(v) << '\n';
    text << "  endloop\n endfacet\n";
  }
  text << "endsolid cube\n";
  const MeshFile read = read_mesh(write("cube.stl", text.str()));
  EXPECT_EQ(read.mesh.name, "cube");
  expect_unit_cube(read, 12);
}

TEST_F(MeshIo, ObjCubeThroughAssimp) {
  // OBJ quads are triangulated on import: 6 faces -> 12 panels.
  const auto c = cube_corners(Vec3(-0.5, -0.5, -2), Vec3(0.5, 0.5, -1));
  std::ostringstream text;
  for (const Vec3& v : c) text << "v " << xyz(v) << '\n';
  for (const auto& f : kCubeFaces) text << "f " << f[0] + 1 << ' ' << f[1] + 1 << ' ' << f[2] + 1 << ' ' << f[3] + 1 << '\n';
  expect_unit_cube(read_mesh(write("cube.obj", text.str())), 12);
}

TEST_F(MeshIo, ExtensionIsCaseInsensitive) {
  const std::string file = path("upper.GDF");
  write_gdf(make_box(1, 1, 1, 1, 1, 1), file);
  EXPECT_EQ(read_mesh(file).mesh.size(), 5u);
}

// ----- errors: one line, naming the file and the line (or face) -----

void expect_error(const std::string& message, const std::vector<std::string>& parts) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_FALSE(message.empty()) << "no InputError";
  for (const std::string& part : parts) EXPECT_THAT(message, HasSubstr(part));
}

TEST_F(MeshIo, ErrorMissingFile) {
  expect_error(read_error(path("missing.gdf")), {"missing.gdf", "no such file"});
  expect_error(read_error(path("missing.stl")), {"missing.stl"});
}

TEST_F(MeshIo, ErrorUnknownExtension) {
  expect_error(read_error(write("mesh.xyz", "1 2 3\n")), {"mesh.xyz", "unknown mesh format"});
}

TEST_F(MeshIo, ErrorGdfHeaderNotNumeric) {
  expect_error(read_error(write("bad_header.gdf", "title\nULEN 9.81\n0 0\n1\n")), {"bad_header.gdf:2:", "ULEN"});
  expect_error(read_error(write("bad_flags.gdf", "title\n1 9.81\n0 x\n1\n")), {"bad_flags.gdf:3:"});
  expect_error(read_error(write("isx_two.gdf", "title\n1 9.81\n2 0\n1\n")), {"isx_two.gdf:3:", "ISX"});
  expect_error(read_error(write("truncated.gdf", "title\n1 9.81\n")), {"truncated.gdf:3:"});
}

TEST_F(MeshIo, ErrorGdfNpanNotPositiveInteger) {
  for (const std::string npan : {"0", "-3", "2.5", "many", ""}) {
    expect_error(read_error(write("npan.gdf", gdf_text("t", npan, "0 0 -1 1 0 -1 1 1 -1 0 1 -1\n"))),
                 {"npan.gdf:4:", "NPAN"});
  }
}

TEST_F(MeshIo, ErrorGdfFewerPanelsThanNpan) {
  // Lines 5-6: panel 1; line 7: 9 of panel 2's 12 numbers, then the file ends.
  expect_error(read_error(write("short.gdf", gdf_text("t", "2",
                                                      "0 0 -1 1 0 -1\n1 1 -1 0 1 -1\n0 0 -2 1 0 -2 1 1 -2\n"))),
               {"short.gdf:7:", "panel 2", "found 9", "file ends"});
}

TEST_F(MeshIo, ErrorGdfNonFiniteOrNonNumericCoordinate) {
  expect_error(read_error(write("nan.gdf", gdf_text("t", "1", "0 0 -1\n1 0 -1\n1 nan -1\n0 1 -1\n"))),
               {"nan.gdf:7:", "panel 1", "non-finite"});
  expect_error(read_error(write("inf.gdf", gdf_text("t", "1", "0 0 -1\n1 0 -1\n1 1 -1\n0 1 -inf\n"))),
               {"inf.gdf:8:", "panel 1"});
  expect_error(read_error(write("word.gdf", gdf_text("t", "1", "0 0 -1\n1 0 -1\n1 1 -1\n0 one -1\n"))),
               {"word.gdf:8:", "'one'"});
}

TEST_F(MeshIo, ErrorGdfDegeneratePanel) {
  expect_error(read_error(write("degenerate.gdf", gdf_text("t", "2",
                                                           "0 0 -1\n1 0 -1\n1 1 -1\n0 1 -1\n"
                                                           "0 0 -2\n0 0 -2\n1 0 -2\n1 0 -2\n"))),
               {"degenerate.gdf:12:", "panel 2", "fewer than 3 distinct vertices"});
}

TEST_F(MeshIo, ErrorNemoh) {
  const std::string nodes = "1 0 0 -1\n2 1 0 -1\n3 1 1 -1\n4 0 1 -1\n0 0 0 0\n";
  expect_error(read_error(write("header.dat", "two zero\n" + nodes + "1 2 3 4\n0 0 0 0\n")), {"header.dat:1:"});
  expect_error(read_error(write("unknown_node.dat", "2 0\n" + nodes + "1 2 3 4\n4 3 2 9\n0 0 0 0\n")),
               {"unknown_node.dat:8:", "panel 2", "node 9"});
  expect_error(read_error(write("degenerate.dat", "2 0\n" + nodes + "1 1 2 2\n0 0 0 0\n")),
               {"degenerate.dat:7:", "panel 1", "fewer than 3"});
  expect_error(read_error(write("bad_coordinate.dat", "2 0\n1 0 0 -1\n2 1 zero -1\n")), {"bad_coordinate.dat:3:"});
  expect_error(read_error(write("nan_node.dat", "2 0\n1 0 0 -1\n2 1 nan -1\n")), {"nan_node.dat:3:", "node 2"});
  expect_error(read_error(write("no_end.dat", "2 0\n1 0 0 -1\n2 1 0 -1\n")), {"no_end.dat:3:", "0 0 0 0"});
  expect_error(read_error(write("no_panels.dat", "2 0\n" + nodes + "0 0 0 0\n")), {"no_panels.dat", "no panels"});
}

TEST_F(MeshIo, ErrorTriangleMeshUnreadable) {
  expect_error(read_error(write("garbage.stl", "this is not an STL file\n")), {"garbage.stl"});
  expect_error(read_error(write("empty.obj", "# nothing here\n")), {"empty.obj"});
}

TEST_F(MeshIo, ErrorWriteGdfToMissingDirectory) {
  try {
    write_gdf(make_box(1, 1, 1, 1, 1, 1), path("no/such/dir/out.gdf"));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(std::string(e.what()), HasSubstr("out.gdf"));
  }
}

}  // namespace
}  // namespace tethys::io
