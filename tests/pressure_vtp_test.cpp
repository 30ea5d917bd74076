// Panel pressures for ParaView (io::write_pressure_vtp, `tethys solve --vtp-omega`): the file is
// well-formed VTK XML PolyData, every cell array has one value per hull panel, and the values are
// the pressures p = −iωρφ of the solver's potentials (radiation per unit motion amplitude).
#include "run_binary.hpp"

#include "bem/solver.hpp"
#include "io/gdf_writer.hpp"
#include "io/mesh_writers.hpp"
#include "mesher/primitive_shapes.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

namespace tethys {
namespace {

namespace fs = std::filesystem;

/// One element of a small XML document: name, attributes, text and children.
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<XmlElement> children;

  [[nodiscard]] const XmlElement* child(const std::string& n) const {
    for (const XmlElement& c : children) {
      if (c.name == n) return &c;
    }
    return nullptr;
  }
};

/// A strict parser for the XML that VTK writes (declaration, elements, attributes in double
/// quotes, text; no comments, CDATA or entities). Throws std::runtime_error on anything
/// malformed, mismatched tags included, so a passing parse means a well-formed document.
class XmlParser {
 public:
  explicit XmlParser(std::string text) : s_(std::move(text)) {}

  XmlElement document() {
    skip_space();
    if (s_.compare(at_, 5, "<?xml") == 0) {
      const std::size_t end = s_.find("?>", at_);
      if (end == std::string::npos) fail("unterminated declaration");
      at_ = end + 2;
    }
    skip_space();
    XmlElement root = element();
    skip_space();
    if (at_ != s_.size()) fail("text after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML: " + what + " at byte " + std::to_string(at_));
  }
  void skip_space() {
    while (at_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[at_]))) ++at_;
  }
  std::string name() {
    const std::size_t start = at_;
    while (at_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[at_])) || s_[at_] == '_' || s_[at_] == '-')) ++at_;
    if (at_ == start) fail("expected a name");
    return s_.substr(start, at_ - start);
  }
  XmlElement element() {
    if (s_[at_] != '<') fail("expected '<'");
    ++at_;
    XmlElement e;
    e.name = name();
    while (true) {
      skip_space();
      if (at_ >= s_.size()) fail("unterminated tag <" + e.name);
      if (s_.compare(at_, 2, "/>") == 0) {
        at_ += 2;
        return e;
      }
      if (s_[at_] == '>') {
        ++at_;
        break;
      }
      const std::string key = name();
      if (s_[at_] != '=' || s_[at_ + 1] != '"') fail("attribute " + key + " without =\"...\"");
      at_ += 2;
      const std::size_t end = s_.find('"', at_);
      if (end == std::string::npos) fail("unterminated attribute " + key);
      if (!e.attributes.emplace(key, s_.substr(at_, end - at_)).second) fail("attribute " + key + " given twice");
      at_ = end + 1;
    }
    while (true) {
      const std::size_t lt = s_.find('<', at_);
      if (lt == std::string::npos) fail("element <" + e.name + "> is not closed");
      e.text += s_.substr(at_, lt - at_);
      at_ = lt;
      if (s_.compare(at_, 2, "</") == 0) {
        at_ += 2;
        if (name() != e.name) fail("</...> does not match <" + e.name + ">");
        skip_space();
        if (s_[at_] != '>') fail("expected '>'");
        ++at_;
        return e;
      }
      e.children.push_back(element());
    }
  }

  std::string s_;
  std::size_t at_{0};
};

std::vector<double> values_of(const XmlElement& array) {
  std::istringstream in(array.text);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

/// Cell-data arrays of a .vtp by name, after checking its VTK structure.
std::map<std::string, std::vector<double>> cell_arrays(const XmlElement& root, std::size_t& polys, double& omega) {
  EXPECT_EQ(root.name, "VTKFile");
  EXPECT_EQ(root.attributes.at("type"), "PolyData");
  const XmlElement* poly = root.child("PolyData");
  if (!poly) throw std::runtime_error("no PolyData");
  const XmlElement* field = poly->child("FieldData");
  if (!field || !field->child("DataArray")) throw std::runtime_error("no FieldData omega");
  omega = values_of(*field->child("DataArray")).at(0);
  const XmlElement* piece = poly->child("Piece");
  if (!piece) throw std::runtime_error("no Piece");
  polys = std::stoul(piece->attributes.at("NumberOfPolys"));
  const std::size_t points = std::stoul(piece->attributes.at("NumberOfPoints"));
  EXPECT_EQ(values_of(*piece->child("Points")->child("DataArray")).size(), 3 * points);
  const XmlElement* cells = piece->child("Polys");
  std::map<std::string, std::vector<double>> polys_arrays, out;
  for (const XmlElement& a : cells->children) polys_arrays[a.attributes.at("Name")] = values_of(a);
  EXPECT_EQ(polys_arrays["offsets"].size(), polys);
  EXPECT_EQ(polys_arrays["connectivity"].size(), points);
  EXPECT_EQ(polys_arrays["offsets"].back(), static_cast<double>(points));
  for (const XmlElement& a : piece->child("CellData")->children) {
    EXPECT_EQ(a.name, "DataArray");
    EXPECT_TRUE(out.emplace(a.attributes.at("Name"), values_of(a)).second) << "array named twice";
  }
  return out;
}

TEST(PressureVtp, WellFormedOneValuePerHullPanelAndThePressureOfThePotential) {
  // A coarse floating hemisphere (8 x 16 panels) and one lid panel: lid panels carry no
  // potential, so the file has the hull panels only.
  PanelMesh mesh = make_floating_hemisphere(1.0, 8, 16);
  for (MemberId& m : mesh.member) m = MemberId{7};
  mesh.add(make_panel({Vec3(-0.2, -0.2, 0), Vec3(0.2, -0.2, 0), Vec3(0.2, 0.2, 0), Vec3(-0.2, 0.2, 0)}), MemberId{0},
           PanelKind::lid);
  const std::size_t hull = mesh.size() - 1;
  bem::Environment env;
  bem::SolverOptions options;
  options.remove_irregular_frequencies = true;
  bem::BemSolver solver(mesh, env, options);
  const double omega = 2.0;
  const std::vector<double> headings{0.0, 22.5};
  const bem::FrequencyResult r = solver.solve(omega, headings);

  const fs::path file = fs::temp_directory_path() / ("tethys_pressure_" + std::to_string(getpid()) + ".vtp");
  io::write_pressure_vtp(mesh, r, headings, env.rho, file.string());
  std::size_t polys = 0;
  double file_omega = 0;
  const auto arrays = cell_arrays(XmlParser(testing::file_bytes(file)).document(), polys, file_omega);
  fs::remove(file);
  EXPECT_EQ(polys, hull);
  EXPECT_EQ(file_omega, omega);
  // member, area, 6 modes and 2 headings x (abs, phase).
  EXPECT_EQ(arrays.size(), 2u + 2 * (6 + headings.size()));
  for (const auto& [name, values] : arrays) EXPECT_EQ(values.size(), hull) << name;
  for (const char* name : {"radiation_pressure_surge_abs", "radiation_pressure_yaw_phase", "diffraction_pressure_0deg_abs",
                           "diffraction_pressure_22.5deg_phase"}) {
    EXPECT_TRUE(arrays.count(name)) << name;
  }
  EXPECT_EQ(arrays.at("member").front(), 7);

  // Values against the potentials: |ω²ρ φ_3| and arg(−iωρ φ_D); the file prints 9 digits.
  constexpr double printed = 1e-8;  // relative: %.9g
  const double deg = 180 / std::numbers::pi;
  for (const std::size_t i : {std::size_t{0}, hull / 2, hull - 1}) {
    const auto e = static_cast<Eigen::Index>(i);
    const double heave = omega * omega * env.rho * std::abs(r.radiation_potential(e, 2));
    EXPECT_NEAR(arrays.at("radiation_pressure_heave_abs")[i], heave, printed * heave) << "panel " << i;
    const std::complex<double> p = std::complex<double>(0, -omega * env.rho) * r.diffraction_potential(e, 1);
    EXPECT_NEAR(arrays.at("diffraction_pressure_22.5deg_abs")[i], std::abs(p), printed * std::abs(p)) << "panel " << i;
    // Degrees up to 180 printed to 9 digits: at most 5e-7 off.
    EXPECT_NEAR(arrays.at("diffraction_pressure_22.5deg_phase")[i], std::arg(p) * deg, 1e-6) << "panel " << i;
    EXPECT_NEAR(arrays.at("area")[i], mesh.panels[i].area, printed * mesh.panels[i].area) << "panel " << i;
  }
  // The file's heave pressure is the one whose integral is the solver's added mass: per unit
  // heave amplitude the in-phase force is ∫ Re(ω²ρφ_3) n3 dS = ω² ρ Re∫φ_3 n3 dS = −ω² A33.
  double sum = 0;
  for (std::size_t i = 0; i < hull; ++i) {
    sum += omega * omega * env.rho * r.radiation_potential(static_cast<Eigen::Index>(i), 2).real() * mesh.panels[i].normal.z() *
           mesh.panels[i].area;
  }
  // The same sum as the solver's, in another order: round-off only.
  EXPECT_NEAR(sum, -omega * omega * r.added_mass(2, 2), 1e-9 * omega * omega * r.added_mass(2, 2));
}

TEST(PressureVtp, RefusesAResultWithoutPotentials) {
  PanelMesh mesh = make_floating_hemisphere(1.0, 4, 8);
  bem::FrequencyResult empty;
  empty.omega = 1;
  EXPECT_THROW(io::write_pressure_vtp(mesh, empty, {0.0}, 1025, "/dev/null"), std::invalid_argument);
}

TEST(PressureVtp, SolveWritesItAtTheNearestFrequency) {
  const fs::path dir = fs::temp_directory_path() / ("tethys_pressure_cli_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  io::write_gdf(make_floating_hemisphere(1.0, 4, 8), (dir / "h.gdf").string());
  const testing::BinaryRun run = testing::run_binary({"solve", "--mesh", (dir / "h.gdf").string(), "--out", (dir / "out").string(),
                                                      "--omega", "1,2,3", "--heading", "0,90", "--vtp-omega", "2.2"});
  ASSERT_EQ(run.exit_status, 0) << run.error;
  std::size_t polys = 0;
  double omega = 0;
  const auto arrays = cell_arrays(XmlParser(testing::file_bytes(dir / "out" / "h_pressure.vtp")).document(), polys, omega);
  EXPECT_EQ(omega, 2.0);
  EXPECT_EQ(polys, 32u);
  EXPECT_TRUE(arrays.count("diffraction_pressure_90deg_abs"));

  const testing::BinaryRun bad = testing::run_binary({"solve", "--mesh", (dir / "h.gdf").string(), "--out", (dir / "out2").string(),
                                                      "--omega", "1", "--vtp-omega", "-1"});
  EXPECT_EQ(bad.exit_status, 2) << bad.error;
  EXPECT_NE(bad.error.find("--vtp-omega"), std::string::npos) << bad.error;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tethys
