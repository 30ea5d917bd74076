// `tethys solve --resume`: a run stopped after two of four frequencies (the test hook
// TETHYS_STOP_AFTER), with a period cut off half-written as a kill would leave it, is resumed and
// must end byte-identical to an uninterrupted run; resuming refuses other settings and results
// without a run record; a run without --resume overwrites and says so.
#include "io/gdf_writer.hpp"
#include "mesher/primitive_shapes.hpp"
#include "run_binary.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace tethys {
namespace {

namespace fs = std::filesystem;
using testing::file_bytes;
using testing::run_binary;

// Every file a solve writes; all must match byte for byte.
const std::vector<std::string> result_files{"hemisphere.1",          "hemisphere.2",          "hemisphere.3",
                                            "hemisphere.hst",        "hemisphere.health.txt", "hemisphere.results.txt",
                                            "hemisphere.run.json",   "hemisphere.nc",         "hemisphere.8",
                                            "hemisphere.9",          "hemisphere_drift_damping.csv"};

class Resume : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tethys_resume_test_" + std::to_string(getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    mesh_ = (dir_ / "hemisphere.gdf").string();
    io::write_gdf(make_floating_hemisphere(1.0, 8, 32), mesh_);  // 256 panels, a fraction of a second a frequency
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// solve arguments for output directory `out` (4 frequencies, 2 headings, 1 thread).
  std::vector<std::string> solve(const std::string& out, std::vector<std::string> extra = {}) const {
    std::vector<std::string> args{"solve",   "--mesh",    mesh_, "--out", (dir_ / out).string(), "--omega",
                                  "0.8,1.2,1.6,2.0", "--heading", "0,45", "--threads", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  fs::path dir_;
  std::string mesh_;
};

TEST_F(Resume, StoppedRunResumedIsByteIdenticalToAnUninterruptedOne) {
  const testing::BinaryRun full = run_binary(solve("full"));
  ASSERT_EQ(full.exit_status, 0) << full.how() << "\n" << full.error;

  const testing::BinaryRun stopped = run_binary(solve("part"), {"TETHYS_STOP_AFTER=2"});
  ASSERT_EQ(stopped.exit_status, 3) << stopped.how() << "\n" << stopped.error;
  EXPECT_NE(stopped.error.find("TETHYS_STOP_AFTER=2"), std::string::npos) << stopped.error;
  EXPECT_NE(file_bytes(dir_ / "part" / "hemisphere.run.json").find("\"status\": \"incomplete\""), std::string::npos)
      << "a stopped run must not look complete";
  EXPECT_FALSE(fs::exists(dir_ / "part" / "hemisphere.nc")) << "NAME.nc is written at the end only";

  // A kill in the middle of the third period leaves part of its lines: add the first 150 bytes of
  // the third period of NAME.1 and NAME.2 (two whole lines and a cut-off one) from the full run,
  // and of the mean drift files NAME.8 and NAME.9, which are written before the checkpoint.
  for (const char* extension : {"1", "2", "8", "9"}) {
    const fs::path part = dir_ / "part" / (std::string("hemisphere.") + extension);
    const std::string have = file_bytes(part), want = file_bytes(dir_ / "full" / (std::string("hemisphere.") + extension));
    ASSERT_LT(have.size() + 150, want.size());
    ASSERT_EQ(want.substr(0, have.size()), have) << "the first two periods must already agree";
    std::ofstream(part, std::ios::binary | std::ios::app) << want.substr(have.size(), 150);
  }

  const testing::BinaryRun resumed = run_binary(solve("part", {"--resume"}));
  ASSERT_EQ(resumed.exit_status, 0) << resumed.how() << "\n" << resumed.error;
  EXPECT_NE(resumed.error.find("resuming: 2 of 4 frequencies already in"), std::string::npos) << resumed.error;
  EXPECT_NE(resumed.error.find("(2/2)"), std::string::npos) << "only the 2 missing frequencies are solved:\n"
                                                           << resumed.error;
  for (const std::string& name : result_files) {
    const std::string a = file_bytes(dir_ / "full" / name), b = file_bytes(dir_ / "part" / name);
    if (name == "hemisphere.nc" && a.empty()) continue;  // written only where NetCDF output exists
    EXPECT_FALSE(a.empty()) << name;
    EXPECT_TRUE(a == b) << name << " differs after --resume (" << a.size() << " vs " << b.size() << " bytes)";
  }

  // Resuming a finished run solves nothing and changes nothing.
  const std::string before = file_bytes(dir_ / "part" / "hemisphere.1");
  const testing::BinaryRun again = run_binary(solve("part", {"--resume"}));
  EXPECT_EQ(again.exit_status, 0) << again.error;
  EXPECT_NE(again.error.find("nothing to solve"), std::string::npos) << again.error;
  EXPECT_EQ(file_bytes(dir_ / "part" / "hemisphere.1"), before);
}

TEST_F(Resume, RefusesOtherSettingsAndTouchesNothing) {
  ASSERT_EQ(run_binary(solve("out"), {"TETHYS_STOP_AFTER=1"}).exit_status, 3);
  const std::string before = file_bytes(dir_ / "out" / "hemisphere.1");
  struct Change {
    std::vector<std::string> args;
    std::string named;  // the setting the message must name
  };
  const std::vector<Change> changes{
      {{"--resume", "--depth", "50"}, "depth (--depth)"},
      {{"--resume", "--rho", "1000"}, "density (--rho)"},
      {{"--resume", "--ref", "0,0,-0.5"}, "reference point (--ref)"},
  };
  for (const Change& change : changes) {
    const testing::BinaryRun run = run_binary(solve("out", change.args));
    EXPECT_EQ(run.exit_status, 2) << run.how() << "\n" << run.error;
    EXPECT_EQ(run.lines().size(), 1u) << run.error;
    EXPECT_NE(run.error.find(change.named), std::string::npos) << run.error;
    EXPECT_NE(run.error.find("hemisphere.run.json"), std::string::npos) << run.error;
  }
  // Other frequencies: the --omega list is part of the settings.
  std::vector<std::string> args = solve("out", {"--resume"});
  args[6] = "0.8,1.2";
  const testing::BinaryRun omega = run_binary(args);
  EXPECT_EQ(omega.exit_status, 2) << omega.error;
  EXPECT_NE(omega.error.find("frequencies (--omega)"), std::string::npos) << omega.error;
  // Another mesh under the same name (a finer hemisphere).
  io::write_gdf(make_floating_hemisphere(1.0, 8, 36), mesh_);
  const testing::BinaryRun mesh = run_binary(solve("out", {"--resume"}));
  EXPECT_EQ(mesh.exit_status, 2) << mesh.error;
  EXPECT_NE(mesh.error.find("mesh geometry (--mesh)"), std::string::npos) << mesh.error;
  EXPECT_EQ(file_bytes(dir_ / "out" / "hemisphere.1"), before) << "a refused --resume leaves the files as they were";
}

TEST_F(Resume, ResultsWithoutARunRecordAreNotResumed) {
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out" / "hemisphere.1") << "  7.853982E+00     1     1  1.0E+00  1.0E+00\n";
  const testing::BinaryRun run = run_binary(solve("out", {"--resume"}));
  EXPECT_EQ(run.exit_status, 2) << run.how() << "\n" << run.error;
  EXPECT_EQ(run.lines().size(), 1u) << run.error;
  EXPECT_NE(run.error.find("hemisphere.run.json does not"), std::string::npos) << run.error;
}

TEST_F(Resume, NothingToResumeStartsAfreshAndARerunOverwrites) {
  const testing::BinaryRun first = run_binary(solve("out", {"--resume"}));
  ASSERT_EQ(first.exit_status, 0) << first.error;
  EXPECT_NE(first.error.find("no earlier run"), std::string::npos) << first.error;
  const std::string written = file_bytes(dir_ / "out" / "hemisphere.1");
  const testing::BinaryRun second = run_binary(solve("out"));
  ASSERT_EQ(second.exit_status, 0) << second.error;
  EXPECT_NE(second.error.find("they are overwritten"), std::string::npos) << second.error;
  EXPECT_EQ(file_bytes(dir_ / "out" / "hemisphere.1"), written) << "same settings, same bytes";
  EXPECT_NE(file_bytes(dir_ / "out" / "hemisphere.run.json").find("\"status\": \"complete\""), std::string::npos);
}

}  // namespace
}  // namespace tethys
