// What makes `tethys solve --resume` safe: the run record DIR/NAME.run.json (the settings a run
// was started with, and whether it finished), the full-precision checkpoint DIR/NAME.results.txt
// (one line per solved frequency, so a resumed run can rebuild every result), and the scan that
// finds which frequencies of an interrupted run are completely on disk and cuts off the rest.
//
// Streamed files of a run, all with one block of lines per frequency, in the order of the omega list
// (docs/file_formats.md):
//   NAME.1          lines of one period, I J increasing, ending with the pair 6 6 (always written)
//   NAME.2, NAME.3  6 x (number of headings) lines per period, heading outer, mode inner
//   NAME.health.txt '#' header lines, then one line per frequency (io/health_report.hpp)
//   NAME.results.txt '#' header lines, then one line per frequency (this file)
// A frequency is complete when its block is whole (every line ended by '\n' and of the expected
// form) in all five files; the first incomplete one and everything after it are cut off.
#pragma once

#include "bem/results.hpp"
#include "mesher/panel_mesh.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace tethys::io {

/// The settings that determine every number a run writes. Two runs with equal settings write
/// byte-identical files (the solver is deterministic for a given thread count).
struct RunSettings {
  std::string mesh_path;              ///< as given on the command line (informative, not compared)
  std::string mesh_fingerprint;       ///< mesh_fingerprint() of the mesh as solved
  std::size_t panels{0};              ///< panels of the full mesh
  double ulen{1};                     ///< WAMIT length scale of the output files [m]
  std::vector<double> omega;          ///< [rad/s], in solve order
  std::vector<double> heading_deg;    ///< [deg]
  double depth{0};                    ///< [m]; +inf = deep water
  double rho{0};                      ///< [kg/m^3]
  double g{0};                        ///< [m/s^2]
  std::array<double, 3> reference_point{0, 0, 0};  ///< [m]
  std::string symmetry;               ///< symmetry planes used: "none", "x", "y" or "xy"
  bool lid{false};                    ///< irregular frequencies removed (--lid)
};

/// 64-bit FNV-1a hash (16 hex digits) of every panel's vertex count, vertex coordinates (their bit
/// patterns) and kind: any change to the geometry changes it.
[[nodiscard]] std::string mesh_fingerprint(const PanelMesh& mesh);

/// DIR/NAME.run.json.
[[nodiscard]] std::filesystem::path run_record_path(const std::filesystem::path& directory, const std::string& name);

/// Writes DIR/NAME.run.json (creating DIR): a small JSON object, one key per line, numbers with 17
/// significant digits (exact round trip), "status": "incomplete" or "complete". Replaces the file
/// atomically (write, then rename). Throws InputError naming the path if it cannot be written.
void write_run_record(const std::filesystem::path& directory, const std::string& name, const RunSettings& settings,
                      bool complete);

/// The result files a run writes in DIR that exist now (NAME.1, .2, .3, .hst, .health.txt,
/// .results.txt, .nc, .run.json), for the "overwriting" note.
[[nodiscard]] std::vector<std::filesystem::path> existing_results(const std::filesystem::path& directory,
                                                                  const std::string& name);

/// What prepare_resume found.
struct ResumePoint {
  bool earlier_run{false};        ///< DIR held a run record of these settings
  bool earlier_complete{false};   ///< ... marked complete
  std::size_t complete_frequencies{0};  ///< leading entries of settings.omega completely on disk
  std::vector<bem::FrequencyResult> results;  ///< their results from NAME.results.txt (no potentials)
};

/// Prepares DIR for `tethys solve --resume`: reads DIR/NAME.run.json, checks that it was written
/// with `settings` (all but mesh_path), finds the complete frequencies, truncates the five streamed
/// files after the last of them (and the side files NAME.8, .9, _fixed.8, _fixed.9, .5p, .6p after
/// their lines of those periods), and reads their results back. With no record and no result file
/// in DIR there is nothing to resume: returns earlier_run = false and touches nothing. Throws
/// InputError (one line naming the file and the setting that differs) when results exist without a
/// record, the record is unreadable, or a setting differs; the files are left untouched then.
[[nodiscard]] ResumePoint prepare_resume(const std::filesystem::path& directory, const std::string& name,
                                         const RunSettings& settings);

/// Appends the results of one frequency to DIR/NAME.results.txt as one line (creating the file
/// with its header line when `fresh`): omega, wavenumber, A (36, row-major), B (36), then per
/// heading X_diffraction, X_Haskind, X_Froude-Krylov (6 complex each, re im), then the mean drift
/// (a mask of the sets present: 1 momentum fixed, 2 momentum floating, 4 pressure fixed, 8 pressure
/// floating; 6 components per heading of each), dimensional SI, %.17g. Flushed before returning;
/// throws InputError if the file cannot be written.
class ResultCheckpoint final {
 public:
  ResultCheckpoint(const std::filesystem::path& directory, const std::string& name, bool fresh);
  ResultCheckpoint(const ResultCheckpoint&) = delete;
  ResultCheckpoint& operator=(const ResultCheckpoint&) = delete;
  ~ResultCheckpoint();
  void write(const bem::FrequencyResult& result);

 private:
  std::filesystem::path path_;
  std::FILE* file_{nullptr};
};

}  // namespace tethys::io
