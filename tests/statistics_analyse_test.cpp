// `tethys analyse` with sea states end to end on a tiny tethered cylinder: statistics.csv with the
// contract columns (one row per sea state and response), statistics.json, the mispositioning
// table, a scatter diagram from a CSV file, and the one-line refusal of a scatter diagram whose
// probabilities do not sum to 1 (naming the file). Also the section reader's messages.
#include "io/sea_state_reader.hpp"
#include "mesher/errors.hpp"
#include "run_binary.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using tethys::testing::file_bytes;
using tethys::testing::run_binary;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("tethys_statistics_test_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The tiny TLP of analyse_test.cpp (2 m column, 1.5 m draft, four tethers of 2.5 kN in 20 m of
/// water) with four headings (a spread sea needs them), current, wind and the statistics sections.
std::string tiny_model(const std::string& scatter_file) {
  return "name: tiny_tlp\n"
         "environment: {depth: 20, rho: 1025, g: 9.80665}\n"
         "joints:\n"
         "  - {id: keel, x: 0, y: 0, z: -1.5}\n"
         "  - {id: top,  x: 0, y: 0, z: 0.5}\n"
         "members:\n"
         "  - id: 1\n"
         "    name: column\n"
         "    joints: [keel, top]\n"
         "    section: {shape: circular, diameter: 2.0}\n"
         "    ends: [closed, open]\n"
         "    morison: {cd: 0.6, ca: 1.0}\n"
         "    panelling: {circumferential: 12, target_length: 0.5, surface_length: 0.3, growth: 1.3}\n"
         "tethers:\n"
         "  - {id: T1, top: [0.8, 0, -1.5], bottom: [0.8, 0, -20], EA: 1.0e7, pretension: 2526}\n"
         "  - {id: T2, top: [0, 0.8, -1.5], bottom: [0, 0.8, -20], EA: 1.0e7, pretension: 2526}\n"
         "  - {id: T3, top: [-0.8, 0, -1.5], bottom: [-0.8, 0, -20], EA: 1.0e7, pretension: 2526}\n"
         "  - {id: T4, top: [0, -0.8, -1.5], bottom: [0, -0.8, -20], EA: 1.0e7, pretension: 2526}\n"
         "solve:\n"
         "  omega: [0.5, 1.0, 2.0, 3.0]\n"
         "  headings_deg: [0, 90, 180, 270]\n"
         "mass: {mass: 3800, centre_of_gravity: [0, 0, -0.5], radii_of_gyration: [0.8, 0.8, 0.7]}\n"
         "current:\n"
         "  - {z: 0, speed: 0.2, direction_deg: 0}\n"
         "  - {z: -20, speed: 0.1, direction_deg: 0}\n"
         "wind:\n"
         "  speed: 8\n"
         "  spectrum: npd\n"
         "  areas: [{name: deck, area: 4, shape_coefficient: 1.0, centre: [0, 0, 2]}]\n"
         "sea_states:\n"
         "  - {name: operating, spectrum: jonswap, hs: 0.4, tp: 4, gamma: 3.3, heading_deg: 0}\n"
         "  - {name: spread, spectrum: torsethaugen, hs: 0.4, tp: 5, heading_deg: 0, spreading_s: 4, spreading_headings: 5}\n"
         "scatter_diagram: {file: " + scatter_file + ", spectrum: pierson_moskowitz}\n"
         "statistics:\n"
         "  asymmetry_factor: 1.1\n"
         "  points: [{name: deck_centre, point: [0, 0, 1.5]}]\n"
         "  deck_points: [{name: D1, point: [1.0, 0, 0.5]}, {name: D2, point: [1.8, 0.6, 0.5]}]\n"
         "  mispositioning:\n"
         "    - {name: T1_off_1m, tethers: [T1], offset: [1.0, 0, 0]}\n";
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

TEST(StatisticsRun, TinyTlpSeaStatesEndToEnd) {
  const fs::path dir = scratch("tiny");
  std::ofstream(dir / "scatter.csv") << "# Hs [m] down, Tp [s] across\nhs\\tp,3,5\n0.2,0.5,0.25\n0.4,0,0.25\n";
  const fs::path model = dir / "tiny.yaml";
  std::ofstream(model) << tiny_model("scatter.csv");
  const fs::path out = dir / "out";
  const auto run = run_binary({"analyse", model.string(), "--out", out.string(), "--threads", "1"}, {}, 120);
  ASSERT_TRUE(run.exited()) << run.how() << "\n" << run.error;
  ASSERT_EQ(run.exit_status, 0) << run.error;

  const auto rows = csv_rows(out / "statistics.csv");
  ASSERT_GT(rows.size(), 1u);
  const std::string header =
      "sea_state,response,sigma,tz_s,mpm,unit,mean,sigma_slow_drift,sigma_wind_gust,sigma_low_frequency,"
      "tz_low_frequency_s,mpm_low_frequency,max,min,hs_m,tp_s,probability";
  EXPECT_EQ(file_bytes(out / "statistics.csv").substr(0, header.size()), header);
  // 2 given + 3 non-empty scatter cells; per sea state 6 DOF + 6 point rows + 4 tethers + 2 air gaps.
  std::map<std::string, int> per_state;
  std::map<std::string, std::map<std::string, std::vector<std::string>>> cell;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), 17u) << r;
    ++per_state[rows[r][0]];
    cell[rows[r][0]][rows[r][1]] = rows[r];
  }
  EXPECT_EQ(per_state.size(), 5u);
  for (const auto& [name, count] : per_state) EXPECT_EQ(count, 18) << name;
  EXPECT_TRUE(per_state.count("hs0.2_tp3") && per_state.count("hs0.4_tp5")) << run.error;
  for (const auto& [name, responses] : cell) {
    const auto& surge = responses.at("surge");
    const double sigma = std::stod(surge[2]), tz = std::stod(surge[3]), mpm = std::stod(surge[4]);
    EXPECT_GT(sigma, 0) << name;
    EXPECT_GT(tz, 1.0) << name;
    // Rayleigh: MPM = σ √(2 ln(3 h/Tz)), written to 10 digits.
    EXPECT_NEAR(mpm, sigma * std::sqrt(2 * std::log(10800 / tz)), 1e-8 * mpm) << name;
    EXPECT_FALSE(surge[9].empty()) << name << ": the tethered platform has a slow-drift response";
    for (const char* t : {"T1:tension", "T2:tension", "T3:tension", "T4:tension"}) {
      const auto& row = responses.at(t);
      EXPECT_GT(std::stod(row[12]), std::stod(row[6])) << name << " " << t;  // max > static > min
      EXPECT_LT(std::stod(row[13]), std::stod(row[6])) << name << " " << t;
    }
    for (const char* d : {"D1:air_gap", "D2:air_gap"}) {
      const auto& gap = responses.at(d);
      EXPECT_TRUE(gap[12].empty()) << "an air gap has no maximum";
      EXPECT_LT(std::stod(gap[13]), 0.5) << name << ": the minimum air gap is below the still-water clearance";
    }
  }
  // A spread sea (5 headings over ±90°) moves the platform in sway; a long-crested sea from 0° does not.
  EXPECT_GT(std::stod(cell["spread"]["sway"][2]), 1e3 * std::stod(cell["operating"]["sway"][2]) + 1e-12);

  const std::string json = file_bytes(out / "statistics.json");
  for (const char* key : {"\"sea_states\"", "\"name\": \"operating\"", "\"air_gaps\"", "\"tethers\"", "\"drift_source\"",
                          "\"low_frequency_damping\"", "\"crest_source\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  // D2 (0.9 m off the column's wall) has its crest from the BEM's field point; D1, on the wall, is
  // refused by the field-point solve (within half a panel of the hull) and keeps the incident wave.
  EXPECT_NE(json.find("\"crest_source\": \"incident + diffracted + radiated (field points); incident wave only at D1\""),
            std::string::npos) << json.substr(0, 2000);
  EXPECT_NE(json.find("\"deck_point\": \"D2\""), std::string::npos);
  EXPECT_NE(json.find("\"crest\": \"field point\""), std::string::npos);
  EXPECT_NE(json.find("\"crest\": \"incident wave\""), std::string::npos);
  EXPECT_NE(run.error.find("deck point(s) D1 lie above the hull's waterplane or within half a panel of it"), std::string::npos)
      << run.error;
  const auto mis = csv_rows(out / "tether_mispositioning.csv");
  ASSERT_EQ(mis.size(), 5u);  // header + 4 tethers
  EXPECT_EQ(mis[0][0], "case");
  EXPECT_GT(std::stod(mis[1][4]), 0) << "moving T1's anchor 1 m outward stretches T1";
  EXPECT_NE(run.error.find("wrote statistics.csv, statistics.json (5 sea states"), std::string::npos) << run.error;
  fs::remove_all(dir);
}

// The tiny column floating freely (no tethers; mass = its displacement, CoG low enough to be
// stable): surge and sway have no restoring, so their low-frequency response is the damped free
// mass's excursion in the duration (not left blank), said in a note with the steady drift of the
// unbalanced mean load; heave keeps its stationary LF statistics.
TEST(StatisticsRun, FreelyFloatingColumnHasLowFrequencyExcursions) {
  const fs::path dir = scratch("free");
  std::string model = tiny_model("scatter.csv");
  const auto cut = [&](const std::string& from, const std::string& to) {
    const std::size_t a = model.find(from), b = model.find(to, a);
    ASSERT_NE(a, std::string::npos) << from;
    model.erase(a, b - a);
  };
  cut("tethers:\n", "solve:\n");
  cut("  - {name: spread", "statistics:\n");  // one long-crested sea state, no scatter diagram
  cut("  mispositioning:", "\n\n");
  const std::size_t mass = model.find("mass: {mass: 3800, centre_of_gravity: [0, 0, -0.5]");
  ASSERT_NE(mass, std::string::npos);
  model.replace(mass, std::string("mass: {mass: 3800, centre_of_gravity: [0, 0, -0.5]").size(),
                "mass: {mass: 4830.1, centre_of_gravity: [0, 0, -0.9]");  // ρ π 1² 1.5 = 4830.1 kg
  std::ofstream(dir / "free.yaml") << model;
  const fs::path out = dir / "out";
  const auto run = run_binary({"analyse", (dir / "free.yaml").string(), "--out", out.string(), "--threads", "1"}, {}, 120);
  ASSERT_TRUE(run.exited()) << run.how() << "\n" << run.error;
  ASSERT_EQ(run.exit_status, 0) << run.error << "\n" << model;
  std::map<std::string, std::vector<std::string>> operating;
  for (const auto& row : csv_rows(out / "statistics.csv")) {
    if (row.size() > 1 && row[0] == "operating") operating[row[1]] = row;
  }
  ASSERT_TRUE(operating.count("surge") && operating.count("heave")) << file_bytes(out / "statistics.csv");
  EXPECT_GT(std::stod(operating["surge"][9]), 0) << "sigma LF of surge: the excursion in the duration";
  EXPECT_TRUE(operating["surge"][10].empty()) << "an excursion has no zero-crossing period";
  EXPECT_FALSE(operating["heave"][9].empty()) << "heave is restrained: stationary LF statistics";
  EXPECT_NE(run.error.find("no restoring stiffness in surge, sway, yaw: the low-frequency response there is that of a damped free mass"),
            std::string::npos) << run.error;
  EXPECT_NE(run.error.find("surge: the mean load"), std::string::npos) << run.error;
  EXPECT_NE(file_bytes(out / "statistics.json").find("\"low_frequency_excursion\": true"), std::string::npos);
  fs::remove_all(dir);
}

TEST(StatisticsRun, ScatterDiagramNotSummingToOneIsRefusedNamingTheFile) {
  const fs::path dir = scratch("badscatter");
  std::ofstream(dir / "bad_scatter.csv") << "hs\\tp,3,5\n0.2,0.5,0.25\n0.4,0,0.15\n";
  const fs::path model = dir / "tiny.yaml";
  std::ofstream(model) << tiny_model("bad_scatter.csv");
  const auto run = run_binary({"analyse", model.string(), "--out", (dir / "out").string()}, {}, 60);
  ASSERT_TRUE(run.exited()) << run.how();
  EXPECT_EQ(run.exit_status, 2) << run.error;
  ASSERT_EQ(run.lines().size(), 1u) << run.error;
  EXPECT_NE(run.error.find("bad_scatter.csv"), std::string::npos) << run.error;
  EXPECT_NE(run.error.find("sum to 0.9"), std::string::npos) << run.error;
  fs::remove_all(dir);
}

TEST(StatisticsSections, ReaderMessagesNameTheLine) {
  const std::string base = "name: m\n";
  try {
    (void)tethys::io::parse_statistics_sections(base + "sea_states:\n  - {name: a, hs: 2, tp: 8, spectrum: jonswapp}\n", "m.yaml");
    FAIL() << "an unknown spectrum was accepted";
  } catch (const tethys::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("jonswapp"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)tethys::io::parse_statistics_sections(base + "wind: {speed: 30, gust: npd}\n", "m.yaml"), tethys::InputError);
  EXPECT_THROW((void)tethys::io::parse_statistics_sections(
                   base + "scatter_diagram: {hs: [1, 2], tp: [6], probability: [[0.5], [0.4]]}\n", "m.yaml"),
               tethys::InputError);
  const auto ok = tethys::io::parse_statistics_sections(
      base + "sea_states:\n  - {name: a, hs: 2, tp: 8, spreading_s: 2}\n  - {hs: 3, tp: 9, duration_s: 3600}\n", "m.yaml");
  ASSERT_EQ(ok.statistics.sea_states.size(), 2u);
  EXPECT_EQ(ok.statistics.sea_states[0].spreading_headings, 9);  // a spread sea gets 9 headings unless told
  EXPECT_EQ(ok.statistics.sea_states[1].name, "sea_state_2");
  EXPECT_EQ(ok.statistics.sea_states[1].duration, 3600);
}

}  // namespace
