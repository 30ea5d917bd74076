// NAME.8 / NAME.9 written and read back, the field-point CSV reader and its refusals, and
// Aranha's wave-drift damping against a drift table with known derivatives.
#include "bem/wave_drift_damping.hpp"
#include "io/field_point_reader.hpp"
#include "io/model_reader.hpp"
#include "io/wamit_drift_reader.hpp"
#include "io/wamit_writer.hpp"
#include "mesher/errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <tuple>
#include <vector>

namespace {

using namespace tethys;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tethys_mean_drift_files_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bem::Vec6 sample_drift(double omega, double beta, double sign) {
  bem::Vec6 v;
  v << 1234.5 * omega * std::cos(beta), -321.0 * omega * std::sin(beta), 77.0, sign * 5.5, -6.25, 4321.0 * omega * beta;
  return v;
}

// Written with WAMIT's 7 significant digits (%14.6E) and read back: the same to 1e-6 relative.
TEST(MeanDriftFiles, Name8And9AreWrittenAndReadBack) {
  const fs::path dir = scratch("written");
  bem::Environment env;
  const std::vector<double> headings{0.0, 45.0};
  {
    io::WamitWriter writer(dir, "body", env, headings, 2.0);
    for (double omega : {0.5, 1.0}) {
      bem::FrequencyResult r;
      r.omega = omega;
      for (std::size_t b = 0; b < headings.size(); ++b) {
        const double beta = headings[b] * std::numbers::pi / 180;
        bem::Vec6 momentum = sample_drift(omega, beta, 1);
        momentum.segment<3>(2).setZero();  // the far field has surge, sway, yaw only
        r.drift_momentum.fixed.push_back(momentum);
        r.drift_pressure.fixed.push_back(sample_drift(omega, beta, 1));
        r.drift_momentum.floating.push_back(2 * momentum);
        r.drift_pressure.floating.push_back(sample_drift(omega, beta, -1));
      }
      writer.write_drift(r);
    }
  }
  io::WamitScales scales;
  scales.rho = env.rho;
  scales.g = env.g;
  scales.ulen = 2.0;
  const io::WamitMeanDrift m = io::read_wamit_mean_drift(dir / "body.8", scales);
  const io::WamitMeanDrift p = io::read_wamit_mean_drift(dir / "body.9", scales);
  const io::WamitMeanDrift p_fixed = io::read_wamit_mean_drift(dir / "body_fixed.9", scales);
  ASSERT_EQ(m.omega.size(), 2u);
  ASSERT_EQ(m.heading_deg.size(), 2u);
  for (std::size_t f = 0; f < 2; ++f) {
    for (std::size_t b = 0; b < 2; ++b) {
      const double beta = m.heading_deg[b] * std::numbers::pi / 180;
      bem::Vec6 momentum = 2 * sample_drift(m.omega[f], beta, 1);
      momentum.segment<3>(2).setZero();
      for (int i = 0; i < 6; ++i) {
        EXPECT_NEAR(m.drift[f][b](i), momentum(i), 1e-6 * std::abs(momentum(i)) + 1e-12) << "NAME.8 mode " << i + 1;
        EXPECT_NEAR(p.drift[f][b](i), sample_drift(m.omega[f], beta, -1)(i), 1e-6 * std::abs(sample_drift(m.omega[f], beta, -1)(i)) + 1e-12);
        EXPECT_NEAR(p_fixed.drift[f][b](i), sample_drift(m.omega[f], beta, 1)(i), 1e-6 * std::abs(sample_drift(m.omega[f], beta, 1)(i)) + 1e-12);
      }
    }
  }
  // WAMIT's layout: 8 columns, momentum modes 1, 2, 6 only.
  std::ifstream in(dir / "body.8");
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(line.size(), 3 * 14 + 6 + 4 * 14u);
  }
  EXPECT_EQ(lines, 2 * 2 * 3);
  fs::remove_all(dir);
}

TEST(MeanDriftFiles, FieldPointFileIsReadAndBadOnesRefused) {
  const fs::path dir = scratch("points");
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const std::vector<Vec3> points = io::read_field_points(write("good.csv", "x,y,z\n1,2,0\n# a comment\n\n-3.5, 0.25, -1e1\n"));
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1], Vec3(-3.5, 0.25, -10));
  for (const auto& [name, text, says] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"no_header.csv", "1,2,0\n", ":1: the first line must be a header"},
           {"two.csv", "x,y,z\n1,2\n", ":2: a field point is three finite numbers"},
           {"word.csv", "x,y,z\n1,2,abc\n", ":2: a field point is three finite numbers"},
           {"above.csv", "x,y,z\n1,2,0\n1,2,0.5\n", ":3: field point above the free surface"},
           {"empty.csv", "x,y,z\n", "no field points"}}) {
    try {
      (void)io::read_field_points(write(name, text));
      ADD_FAILURE() << name << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)io::read_field_points(dir / "missing.csv"), InputError);
  fs::remove_all(dir);
}

// F̄_x = C ω² cos β, F̄_y = C ω² sin β (the short-wave drift of a circle scaled by ω²): with
// ∂F̄_x/∂ω = 2F̄_x/ω and ∂F̄_x/∂β = −C ω² sin β, Aranha's formula gives
// B_11 = (C ω³/g)(4 cos²β + 2 cos²β + 2 sin²β) = (C ω³/g)(2 + 4 cos²β). The 3-point ω differences
// (one-sided at the ends of the uneven grid) are exact for ω²; 36 headings round the circle leave (Δβ)²/6 = 5.1e-3 relative in ∂/∂β, so at
// most 2 × 5.1e-3 (C ω³/g) in B (the tolerance 1.1e-2 C ω³/g).
TEST(WaveDriftDamping, AranhaFormulaOnAKnownDriftTable) {
  const double C = 1000, g = 9.81;
  const std::vector<double> omega{0.4, 0.5, 0.65, 0.8};
  std::vector<double> heading;
  for (int b = 0; b < 36; ++b) heading.push_back(10.0 * b);
  std::vector<std::vector<bem::Vec6>> drift(omega.size(), std::vector<bem::Vec6>(heading.size(), bem::Vec6::Zero()));
  for (std::size_t f = 0; f < omega.size(); ++f) {
    for (std::size_t b = 0; b < heading.size(); ++b) {
      const double beta = heading[b] * std::numbers::pi / 180;
      drift[f][b](0) = C * omega[f] * omega[f] * std::cos(beta);
      drift[f][b](1) = C * omega[f] * omega[f] * std::sin(beta);
    }
  }
  const auto B = bem::wave_drift_damping(omega, heading, drift, g);
  for (std::size_t f = 0; f < omega.size(); ++f) {
    for (std::size_t b = 0; b < heading.size(); b += 5) {
      const double beta = heading[b] * std::numbers::pi / 180, w3 = C * std::pow(omega[f], 3) / g;
      const double c = std::cos(beta), s = std::sin(beta);
      // B_11 and B_22 as above; B_12 = B_21 = (C ω³/g)(4 sin β cos β + 2 sin β cos β − 2 sin β cos β).
      EXPECT_NEAR(B[f][b](0, 0), w3 * (2 + 4 * c * c), 1.1e-2 * w3) << "omega " << omega[f] << " beta " << heading[b];
      EXPECT_NEAR(B[f][b](1, 1), w3 * (2 + 4 * s * s), 1.1e-2 * w3);
      EXPECT_NEAR(B[f][b](0, 1), w3 * 4 * s * c, 1.1e-2 * w3);
      EXPECT_NEAR(B[f][b](1, 0), w3 * 4 * s * c, 1.1e-2 * w3);
    }
  }
  EXPECT_THROW((void)bem::wave_drift_damping({0.5}, heading, {drift[0]}, g), std::invalid_argument);
}

// A model's solve.field_points are read in order; a point above the surface is refused naming it.
TEST(MeanDriftFiles, ModelFieldPointsAreReadAndAPointAboveTheSurfaceRefused) {
  const fs::path dir = scratch("model");
  const std::string body = "name: column\n"
                           "joints:\n  - {id: a, x: 0, y: 0, z: -1.5}\n  - {id: b, x: 0, y: 0, z: 0.5}\n"
                           "members:\n  - {id: 1, joints: [a, b], section: {shape: circular, diameter: 2.0}, ends: [closed, open]}\n";
  std::ofstream(dir / "good.yaml") << body << "solve:\n  omega: [1.0]\n  field_points: [[5, 0, 0], [0, 4, -1.5]]\n";
  const SpaceFrameModel model = io::read_model((dir / "good.yaml").string());
  ASSERT_TRUE(model.solve.has_value());
  ASSERT_EQ(model.solve->field_points.size(), 2u);
  EXPECT_EQ(model.solve->field_points[1], Vec3(0, 4, -1.5));
  std::ofstream(dir / "above.yaml") << body << "solve:\n  omega: [1.0]\n  field_points: [[5, 0, 0], [0, 4, 0.5]]\n";
  try {
    (void)io::read_model((dir / "above.yaml").string());
    ADD_FAILURE() << "a field point above the surface was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("solve.field_points[2]: above the free surface"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
