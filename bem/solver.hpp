// The BEM solver: for one mesh and environment, solves the radiation (6 rigid modes) and
// diffraction (any list of headings) problems frequency by frequency, with one influence-matrix
// build and one LU factorisation per frequency for all right-hand sides.
#pragma once

#include "bem/influence_matrices.hpp"
#include "bem/results.hpp"
#include "mesher/panel_mesh.hpp"

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace tethys::bem {

/// How BemSolver::solve_each shares the threads out. Rows: one frequency at a time, the assembly's
/// tiles and OpenBLAS's LU on all threads (pays for large meshes). Frequencies: each thread solves
/// whole frequencies alone with its own work matrices (pays for small meshes, where the threaded LU
/// and the tile loop scale poorly). Automatic: frequencies when there are several threads, at most
/// `frequency_parallel_max_panels` unknowns per system and room for the extra matrices; rows
/// otherwise. A lone frequency then goes to one single-threaded worker as well, so that a small
/// mesh's results are the bits of one thread however many frequencies are left (--resume).
enum class ParallelScheme { automatic, rows, frequencies };

/// Automatic choice's limit on the unknowns per system (base hull panels); bem/solver.cpp says
/// where the figure comes from.
[[nodiscard]] std::size_t frequency_parallel_max_panels();

/// Planes of geometric symmetry the solver may use: x = the plane x = 0 (WAMIT ISX), y = the
/// plane y = 0 (WAMIT ISY).
struct SymmetryPlanes {
  bool x{false};
  bool y{false};
};

struct SolverOptions {
  int threads{0};                      ///< OpenMP threads for assembly; 0 = all cores
  Vec3 reference_point{Vec3::Zero()};  ///< rotations and moments are about this point [m]
  /// Symmetry planes to exploit; unset = those the mesh declares (PanelMesh flags). The full mesh
  /// must be symmetric about each plane (checked panel by panel). With k planes the system splits
  /// into 2^k independent ones of N/2^k unknowns (same results, less work).
  std::optional<SymmetryPlanes> symmetry;
  /// Remove irregular frequencies (WAMIT's IRR, Capytaine's lid): the extended boundary condition
  /// — the interior representation must vanish on the body's waterplane — imposed at the lid
  /// panels' centroids (PanelKind::lid) or, without lid panels, at points generated inside the
  /// waterline; the over-determined system is solved by least squares (QR).
  bool remove_irregular_frequencies{false};
  /// Near/far switch of the wave part's panel quadrature (in deep water the defaults hold A, B, X to 1e-4 of an
  /// all-pairs 4 × 4 rule; tests/wave_quadrature_test.cpp).
  WaveQuadrature wave_quadrature;
  /// Rows or frequencies in parallel (solve_each only; solve() always runs rows in parallel).
  ParallelScheme parallel{ParallelScheme::automatic};
};

/// Potentials and free-surface elevation at field points in the fluid, per unit wave amplitude
/// (or unit body velocity for radiation), e^{iωt}, from the body-surface solution.
struct FieldPointResult {
  Eigen::MatrixXcd radiation_potential;    ///< points × 6, per unit velocity of mode j [m²/s per m/s]
  Eigen::MatrixXcd diffraction_potential;  ///< points × headings, φ_I + φ_S [m²/s per m]
  Eigen::MatrixXcd incident_potential;     ///< points × headings, φ_I alone
  /// Elevation η = −(iω/g) φ of the fixed body's diffraction field (points at z = 0), per unit
  /// incident amplitude: its modulus is the crest amplification factor [-].
  Eigen::MatrixXcd diffraction_elevation;
  /// Fluid velocity ∇φ, component c = x, y, z: points × 6 per unit velocity of mode j [m/s per m/s],
  /// and points × headings of the fixed body's diffraction field (incident + scattered) per unit
  /// incident amplitude [m/s per m].
  std::array<Eigen::MatrixXcd, 3> radiation_velocity, diffraction_velocity;
};

/// Owns the frequency-independent parts of a mesh (geometry, Rankine integrals) and the work
/// matrices, reused for every frequency.
class BemSolver final {
 public:
  /// Throws InputError for a mesh that cannot be solved (empty, sea bed above a panel, ...).
  BemSolver(const PanelMesh& mesh, const Environment& environment, const SolverOptions& options = {});
  ~BemSolver();
  BemSolver(const BemSolver&) = delete;
  BemSolver& operator=(const BemSolver&) = delete;

  /// Solves at wave frequency omega [rad/s] (> 0) for the headings [deg].
  [[nodiscard]] FrequencyResult solve(double omega, const std::vector<double>& heading_deg);

  /// Receives frequency `index` (into the omega list) and its result; returns false to stop.
  using ResultSink = std::function<bool(std::size_t index, FrequencyResult&& result)>;
  /// Solves omega[0], omega[1], ... [rad/s] for the headings [deg] and hands each result to
  /// `deliver` in frequency order, on the calling thread, as soon as it and all earlier ones are
  /// done (a caller that writes files there never loses a finished frequency to a later one).
  /// With frequencies in parallel (frequency_workers() > 1) every worker thread has its own work
  /// matrices and assembles and factorises single-threaded, sharing this solver's
  /// frequency-independent data read-only: each result is bit-identical to solve() on 1 thread.
  /// `deliver` may call the const members (field_points) meanwhile. An error at a frequency (its
  /// exception) reaches the caller after the frequencies before it were delivered; an exception
  /// from `deliver` stops the run and is rethrown after the workers finish their frequency.
  void solve_each(const std::vector<double>& omega, const std::vector<double>& heading_deg, const ResultSink& deliver);
  /// Frequencies solve_each would have in flight at once for `frequencies` frequencies (one worker
  /// thread and set of work matrices each); 1 with rows in parallel or a lone frequency.
  [[nodiscard]] int frequency_workers(std::size_t frequencies) const;

  [[nodiscard]] const Hydrostatics& hydrostatics() const;

  /// Field-point potentials from a result of solve() at the same frequency and headings:
  /// 4π φ(x) = ∫_S (φ ∂G/∂n_ξ − G ∂φ/∂n) dS for x in the fluid. Throws InputError for a point
  /// inside the body (double-body solid angle −4π) or closer to the hull than half a panel.
  [[nodiscard]] FieldPointResult field_points(const FrequencyResult& result, const std::vector<double>& heading_deg,
                                              const std::vector<Vec3>& points) const;
  /// Number of symmetry operations used (1, 2 or 4).
  [[nodiscard]] int symmetry_order() const;
  /// Bytes of matrices a solve of `panels` panels with `symmetry_order` operations allocates, with
  /// `workspaces` sets of work matrices (frequencies solved at a time; the Rankine parts are shared).
  [[nodiscard]] static std::size_t required_memory(std::size_t panels, int symmetry_order, int workspaces = 1);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Solves every frequency (BemSolver::solve_each: frequencies in parallel where that pays);
/// `on_frequency` is called in frequency order as soon as each one is done (the writers use it to
/// stream results so a long run never loses finished work).
[[nodiscard]] HydroDatabase solve_frequencies(const PanelMesh& mesh, const Environment& environment,
                                              const std::vector<double>& omega,
                                              const std::vector<double>& heading_deg,
                                              const SolverOptions& options = {},
                                              const std::function<void(const FrequencyResult&)>& on_frequency = {});

}  // namespace tethys::bem
