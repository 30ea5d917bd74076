// WamitWriter: WAMIT column layout, non-dimensional forms (ρ, g, ULEN powers), phase convention,
// omission of zero pairs, and that each period is on disk as soon as write() returns.
#include "io/wamit_writer.hpp"

#include "mesher/errors.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace tethys::io {
namespace {

namespace fs = std::filesystem;
using cd = std::complex<double>;

// %14.6E keeps 7 significant digits: a printed value is within half a unit of the 7th digit.
constexpr double printed_relative = 5.1e-7;

// Deliberately not 1025 / 9.80665 / 1, so that each factor of ρ, g and L is visible.
constexpr double rho = 1000.0;
constexpr double g = 10.0;
constexpr double ulen = 2.0;

fs::path fresh_directory(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tethys_wamit_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::vector<std::string> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<double> numbers(const std::string& line) {
  std::istringstream in(line);
  std::vector<double> values;
  for (double v; in >> v;) values.push_back(v);
  return values;
}

int rotations(int i, int j) { return (i >= 4 ? 1 : 0) + (j >= 4 ? 1 : 0); }

void expect_printed(double printed, double exact, const std::string& what) {
  EXPECT_NEAR(printed, exact, printed_relative * std::abs(exact) + 1e-300)
      << what << ": printed " << printed << ", exact " << exact;
}

/// A made-up result whose non-dimensional values are round numbers: Abar_ij = i + j/10 on the
/// diagonal and a few couplings, Bbar_ii = i/4; everything else exactly zero or negligible.
bem::FrequencyResult made_up_result(double omega, std::size_t headings) {
  bem::FrequencyResult r;
  r.omega = omega;
  r.wavenumber = omega * omega / g;
  for (int i = 1; i <= 6; ++i) {
    const double scale = rho * std::pow(ulen, 3 + rotations(i, i));
    r.added_mass(i - 1, i - 1) = (i + i / 10.0) * scale;
    r.radiation_damping(i - 1, i - 1) = (i / 4.0) * scale * omega;
  }
  // Surge-pitch coupling in A and B (k = 4), kept.
  r.added_mass(0, 4) = r.added_mass(4, 0) = -0.75 * rho * std::pow(ulen, 4);
  r.radiation_damping(0, 4) = r.radiation_damping(4, 0) = 0.125 * rho * std::pow(ulen, 4) * omega;
  // Sway-roll coupling in B only, kept because B is non-negligible.
  r.radiation_damping(1, 3) = 0.5 * rho * std::pow(ulen, 4) * omega;
  // Round-off sized heave-yaw coupling: 1e-14 × the largest diagonal, left out.
  r.added_mass(2, 5) = 1e-14 * r.added_mass(5, 5);
  for (std::size_t h = 0; h < headings; ++h) {
    bem::Vec6c diffraction, haskind;
    for (int i = 1; i <= 6; ++i) {
      const double scale = rho * g * std::pow(ulen, 2 + (i >= 4 ? 1 : 0));
      const double modulus = i + 0.5 * static_cast<double>(h);
      const double phase = (30.0 * i - 100.0 * static_cast<double>(h)) * std::numbers::pi / 180.0;
      diffraction(i - 1) = std::polar(modulus * scale, phase);
      haskind(i - 1) = std::polar(2.0 * modulus * scale, phase);
    }
    r.excitation_diffraction.push_back(diffraction);
    r.excitation_haskind.push_back(haskind);
  }
  return r;
}

TEST(WamitWriter, CreatesFilesAndDirectory) {
  const fs::path dir = fresh_directory("create") / "nested";
  WamitWriter writer(dir, "body", {rho, g}, {0.0}, ulen);
  for (const char* ext : {"1", "2", "3"}) {
    EXPECT_TRUE(fs::exists(dir / (std::string("body.") + ext))) << ext;
    EXPECT_EQ(writer.path(ext), dir / (std::string("body.") + ext));
  }
  EXPECT_FALSE(fs::exists(dir / "body.hst")) << ".hst is written by write_hydrostatics only";
}

TEST(WamitWriter, AddedMassAndDampingNonDimensionalAndZerosOmitted) {
  const fs::path dir = fresh_directory("radiation");
  const double omega = 0.5;
  const bem::FrequencyResult r = made_up_result(omega, 1);
  WamitWriter writer(dir, "body", {rho, g}, {0.0}, ulen);
  writer.write(r);

  const auto lines = read_lines(dir / "body.1");
  std::map<std::pair<int, int>, std::vector<double>> rows;
  for (const auto& line : lines) {
    const auto v = numbers(line);
    ASSERT_EQ(v.size(), 5u) << line;
    expect_printed(v[0], 2 * std::numbers::pi / omega, "PER");
    rows[{static_cast<int>(v[1]), static_cast<int>(v[2])}] = v;
  }
  // 6 diagonal + (1,5), (5,1) in A and B + (2,4) in B only; (3,6) is 1e-14 of A66 and omitted.
  EXPECT_EQ(lines.size(), 9u);
  EXPECT_EQ(rows.count({3, 6}), 0u) << "negligible coupling must be omitted, as WAMIT does";
  EXPECT_EQ(rows.count({1, 2}), 0u) << "exact zero must be omitted";
  ASSERT_EQ(rows.count({2, 4}), 1u) << "a pair with non-zero B must be written";
  for (const auto& [ij, v] : rows) {
    const auto [i, j] = ij;
    const double scale = rho * std::pow(ulen, 3 + rotations(i, j));
    const std::string what = "(" + std::to_string(i) + "," + std::to_string(j) + ")";
    expect_printed(v[3], r.added_mass(i - 1, j - 1) / scale, "Abar" + what);
    expect_printed(v[4], r.radiation_damping(i - 1, j - 1) / (scale * omega), "Bbar" + what);
  }
  // The round numbers themselves: Abar55 = 5.5 with L^5, Bbar15 = 0.125 with L^4.
  EXPECT_DOUBLE_EQ(rows[std::make_pair(5, 5)][3], 5.5);
  EXPECT_DOUBLE_EQ(rows[std::make_pair(1, 5)][3], -0.75);
  EXPECT_DOUBLE_EQ(rows[std::make_pair(1, 5)][4], 0.125);
  // WAMIT's columns: E14.6 period, 2 I6, 2 E14.6; I outer, J inner.
  EXPECT_EQ(lines.front(), "  1.256637E+01     1     1  1.100000E+00  2.500000E-01");
  EXPECT_EQ(lines[1], "  1.256637E+01     1     5 -7.500000E-01  1.250000E-01");
}

TEST(WamitWriter, DiagonalAlwaysWrittenEvenWhenZero) {
  const fs::path dir = fresh_directory("diagonal");
  bem::FrequencyResult r;
  r.omega = 1.0;
  r.added_mass(2, 2) = rho * std::pow(ulen, 3);
  WamitWriter writer(dir, "body", {rho, g}, {}, ulen);
  writer.write(r);
  const auto lines = read_lines(dir / "body.1");
  ASSERT_EQ(lines.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    const auto v = numbers(lines[static_cast<std::size_t>(i)]);
    EXPECT_EQ(v[1], i + 1);
    EXPECT_EQ(v[2], i + 1);
  }
  // Zeros print as +0, never "-0.000000E+00".
  EXPECT_EQ(lines[0], "  6.283185E+00     1     1  0.000000E+00  0.000000E+00");
}

TEST(WamitWriter, ExcitationNonDimensionalAndPhaseConvention) {
  const fs::path dir = fresh_directory("excitation");
  const double omega = 0.8;
  const std::vector<double> headings{0.0, 45.0};
  const bem::FrequencyResult r = made_up_result(omega, headings.size());
  WamitWriter writer(dir, "body", {rho, g}, headings, ulen);
  writer.write(r);

  for (const char* ext : {"2", "3"}) {
    const bool haskind = std::string(ext) == "2";
    const auto lines = read_lines(dir / (std::string("body.") + ext));
    ASSERT_EQ(lines.size(), 12u) << "6 modes × 2 headings in ." << ext;
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const auto v = numbers(lines[n]);
      ASSERT_EQ(v.size(), 7u) << lines[n];
      const std::size_t h = n / 6;  // heading outer, mode inner
      const int i = static_cast<int>(n % 6) + 1;
      expect_printed(v[0], 2 * std::numbers::pi / omega, "PER");
      EXPECT_EQ(v[1], headings[h]);
      EXPECT_EQ(v[2], i);
      const cd x = (haskind ? r.excitation_haskind : r.excitation_diffraction)[h](i - 1) /
                   (rho * g * std::pow(ulen, i >= 4 ? 3 : 2));
      const std::string what = std::string(".") + ext + " mode " + std::to_string(i);
      expect_printed(v[3], std::abs(x), what + " |X|");
      EXPECT_NEAR(v[4], std::arg(x) * 180 / std::numbers::pi, 5e-5) << what << " phase (F6.? digits)";
      expect_printed(v[5], x.real(), what + " Re");
      expect_printed(v[6], x.imag(), what + " Im");
      // X = |X| e^{i phase}: the printed columns agree with each other.
      const cd rebuilt = std::polar(v[3], v[4] * std::numbers::pi / 180);
      EXPECT_NEAR(rebuilt.real(), v[5], 2e-6 * v[3]) << what;
      EXPECT_NEAR(rebuilt.imag(), v[6], 2e-6 * v[3]) << what;
    }
  }
  // Mode 1 of .3, heading 0: |X| = 1, phase 30°. Mode 4 uses L^3: |X| = 4, phase 120°.
  const auto lines3 = read_lines(dir / "body.3");
  EXPECT_EQ(lines3[0], "  7.853982E+00  0.000000E+00     1  1.000000E+00  3.000000E+01  8.660254E-01  5.000000E-01");
  EXPECT_EQ(numbers(lines3[3])[3], 4.0);
  EXPECT_NEAR(numbers(lines3[3])[4], 120.0, 1e-9);
  // Heading 45, mode 1: phase 30 - 100 = -70°.
  EXPECT_NEAR(numbers(lines3[6])[4], -70.0, 1e-9);
}

TEST(WamitWriter, EachPeriodIsOnDiskWhileTheWriterIsOpen) {
  const fs::path dir = fresh_directory("flush");
  WamitWriter writer(dir, "body", {rho, g}, {0.0}, ulen);
  writer.write(made_up_result(0.5, 1));
  EXPECT_EQ(read_lines(dir / "body.1").size(), 9u);
  EXPECT_EQ(read_lines(dir / "body.2").size(), 6u);
  EXPECT_EQ(read_lines(dir / "body.3").size(), 6u);
  writer.write(made_up_result(1.0, 1));
  EXPECT_EQ(read_lines(dir / "body.1").size(), 18u);
  EXPECT_EQ(read_lines(dir / "body.3").size(), 12u);
  expect_printed(numbers(read_lines(dir / "body.3").back())[0], 2 * std::numbers::pi, "second PER");
}

TEST(WamitWriter, HydrostaticsAllPairsWithWamitPowersOfL) {
  const fs::path dir = fresh_directory("hst");
  bem::Hydrostatics hs;
  const double rg = rho * g;
  hs.stiffness(2, 2) = 3.0 * rg * std::pow(ulen, 2);                              // k = 2
  hs.stiffness(2, 3) = hs.stiffness(3, 2) = -0.25 * rg * std::pow(ulen, 3);      // k = 3
  hs.stiffness(2, 4) = hs.stiffness(4, 2) = 0.5 * rg * std::pow(ulen, 3);        // k = 3
  hs.stiffness(3, 3) = -40.0 * rg * std::pow(ulen, 4);                            // k = 4
  hs.stiffness(4, 4) = 50.0 * rg * std::pow(ulen, 4);
  hs.stiffness(3, 5) = 7.0 * rg * std::pow(ulen, 4);
  {
    WamitWriter writer(dir, "body", {rho, g}, {0.0}, ulen);
    writer.write_hydrostatics(hs);
    const auto lines = read_lines(dir / "body.hst");  // complete before the writer closes
    ASSERT_EQ(lines.size(), 36u);
    for (std::size_t n = 0; n < 36; ++n) {
      const auto v = numbers(lines[n]);
      ASSERT_EQ(v.size(), 3u);
      const int i = static_cast<int>(n / 6) + 1, j = static_cast<int>(n % 6) + 1;
      EXPECT_EQ(v[0], i);
      EXPECT_EQ(v[1], j);
      expect_printed(v[2], hs.stiffness(i - 1, j - 1) / (rg * std::pow(ulen, 2 + rotations(i, j))),
                     "Cbar(" + std::to_string(i) + "," + std::to_string(j) + ")");
    }
    EXPECT_EQ(lines[14], "     3     3   3.000000E+00");  // layout of WAMIT's .hst (r-test)
    EXPECT_EQ(lines[15], "     3     4  -2.500000E-01");
    EXPECT_EQ(lines[21], "     4     4  -4.000000E+01");
    EXPECT_EQ(lines[0], "     1     1   0.000000E+00");
  }
}

TEST(WamitWriter, FrequencyLimitsUseWamitPeriodCodes) {
  const fs::path dir = fresh_directory("limits");
  WamitWriter writer(dir, "body", {rho, g}, {0.0}, ulen);
  bem::FrequencyResult zero = made_up_result(1.0, 1);
  zero.omega = 0.0;
  bem::FrequencyResult infinite = zero;
  infinite.omega = std::numeric_limits<double>::infinity();
  writer.write(zero);
  writer.write(infinite);
  const auto lines = read_lines(dir / "body.1");
  ASSERT_FALSE(lines.empty());
  for (const auto& line : lines) EXPECT_EQ(numbers(line).size(), 4u) << "no B column: " << line;
  EXPECT_EQ(numbers(lines.front())[0], -1.0);
  EXPECT_EQ(numbers(lines.back())[0], 0.0);
  EXPECT_TRUE(read_lines(dir / "body.3").empty()) << "no excitation at the limits";
}

TEST(WamitWriter, RejectsMismatchedHeadingsAndUnwritableDirectory) {
  const fs::path dir = fresh_directory("errors");
  WamitWriter writer(dir, "body", {rho, g}, {0.0, 90.0}, ulen);
  EXPECT_THROW(writer.write(made_up_result(0.5, 1)), std::invalid_argument);
  bem::FrequencyResult no_excitation = made_up_result(0.5, 0);
  EXPECT_NO_THROW(writer.write(no_excitation)) << "results without excitation write .1 only";

  std::ofstream(dir / "a_file") << "x";
  EXPECT_THROW(WamitWriter(dir / "a_file", "body", {rho, g}, {0.0}), InputError);
  EXPECT_THROW(WamitWriter(dir, "body", {rho, g}, {0.0}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace tethys::io
