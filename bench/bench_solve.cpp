// End-to-end timing of the BEM on truncated-cylinder meshes of about 500, 2000 and 4000 panels,
// full and with two planes of symmetry, 10 frequencies, 6 radiation + 1 diffraction problems, on
// 1 and 2 threads, deep water, and finite depth (h = 2 drafts) on the full mesh; on 1 thread also
// deep water with the plain centroid rule on far pairs ("inf, centroid": what the far panels'
// second-moment correction costs, bem/far_moment_correction.hpp); on 2 threads and below 3,000
// panels also whole frequencies in parallel (BemSolver::solve_each). Prints per
// frequency the total, assembly, LU and the rest, the LU's GFLOP/s, the assembly's cost per
// panel pair, and the ratios to a bare OpenBLAS zgetrf of the same N timed in the same run (the
// issue's targets are ratios: wall-clock times on a shared machine are not comparable between runs).
// Usage: bench_solve [max_panels] (default 4100) — writes a Markdown table to stdout.
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"

#include <lapacke.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

extern "C" void openblas_set_num_threads(int num_threads);

namespace {

using namespace tethys;

// Best of two: the first call also pays for fresh memory and OpenBLAS's thread start.
double bare_lu_seconds(int n) {
  std::vector<std::complex<double>> a(static_cast<std::size_t>(n) * n);
  std::vector<lapack_int> piv(n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  double best = 1e30;
  for (int rep = 0; rep < 2; ++rep) {
    for (auto& x : a) x = {u(rng), u(rng)};
    for (int k = 0; k < n; ++k) a[static_cast<std::size_t>(k) * n + k] += 2.0 * n;
    const auto t0 = std::chrono::steady_clock::now();
    LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, reinterpret_cast<lapack_complex_double*>(a.data()), n, piv.data());
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

struct MeshSize {
  int azimuth, vertical, radial;
};

struct Case {
  bool symmetry;
  double depth;
  bool far_moments{true};  // false: the plain centroid rule on far pairs (what the moments cost)
  bool frequencies_parallel{false};  // BemSolver::solve_each with whole frequencies per thread
};

}  // namespace

int main(int argc, char** argv) {
  const std::size_t max_panels = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 4100;
  const std::vector<MeshSize> sizes{{32, 12, 4}, {64, 24, 8}, {92, 34, 10}};
  const double draft = 1.5;
  // The process-wide deep-water tables are built on first use (~0.2 s): before any timing.
  (void)bem::make_deep_water_green(1.0);
  std::printf("| panels | symmetry | depth | threads | total s | assembly s | LU s | rest s | LU GFLOP/s | assembly ns/pair | bare zgetrf(N) s | total / bare | assembly / bare |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const MeshSize& m : sizes) {
    const PanelMesh mesh = make_vertical_cylinder(1.0, draft, m.azimuth, m.vertical, m.radial, true);
    const int n = static_cast<int>(mesh.size());
    if (static_cast<std::size_t>(n) > max_panels) break;
    for (int threads : {1, 2}) {
      omp_set_num_threads(threads);
      openblas_set_num_threads(threads);
      const double bare = bare_lu_seconds(n);
      std::vector<Case> cases{{false, std::numeric_limits<double>::infinity()}, {true, std::numeric_limits<double>::infinity()}};
      if (n < 3000) cases.push_back({false, 2 * draft});  // finite depth: same mesh, h = 2 drafts
      if (threads == 1) cases.push_back({false, std::numeric_limits<double>::infinity(), false});
      // Frequencies in parallel (the automatic choice for small meshes): per-frequency wall time is
      // the run's over 10; assembly and LU are each worker's own, per frequency.
      if (threads == 2 && n < 3000) cases.push_back({false, std::numeric_limits<double>::infinity(), true, true});
      for (const Case& c : cases) {
        bem::SolverOptions options;
        options.threads = threads;
        options.symmetry = bem::SymmetryPlanes{c.symmetry, c.symmetry};
        options.wave_quadrature.far_second_moments = c.far_moments;
        bem::Environment environment;
        environment.depth = c.depth;
        double total = 0, assembly = 0, lu = 0;
        int order = 1;
        const int frequencies = 10;
        std::vector<double> omega;
        for (int k = 0; k < frequencies; ++k) omega.push_back(0.4 + 0.3 * k);
        if (c.frequencies_parallel) {
          options.parallel = bem::ParallelScheme::frequencies;
          bem::BemSolver parallel_solver(mesh, environment, options);
          const auto t0 = std::chrono::steady_clock::now();
          parallel_solver.solve_each(omega, {0.0}, [&](std::size_t, bem::FrequencyResult&& r) {
            assembly += r.assembly_seconds;
            lu += r.factorisation_seconds;
            return true;
          });
          total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        } else {
          bem::BemSolver solver(mesh, environment, options);
          order = solver.symmetry_order();
          for (double w : omega) {
            const bem::FrequencyResult r = solver.solve(w, {0.0});
            total += r.total_seconds;
            assembly += r.assembly_seconds;
            lu += r.factorisation_seconds;
          }
        }
        total /= frequencies, assembly /= frequencies, lu /= frequencies;
        const double nb = static_cast<double>(n) / order;
        const double gflops = order * 8.0 / 3.0 * nb * nb * nb / 1e9 / lu;
        // Matrix entries written per frequency: order parities × nb × nb.
        const double pair_ns = assembly / (order * nb * nb) * 1e9;
        char depth[32];
        if (std::isfinite(c.depth)) std::snprintf(depth, sizeof depth, "%.0f m", c.depth);
        else std::snprintf(depth, sizeof depth, c.frequencies_parallel ? "inf, frequencies in parallel" : c.far_moments ? "inf" : "inf, centroid");
        std::printf("| %d | %s | %s | %d | %.3f | %.3f | %.3f | %.3f | %.1f | %.1f | %.3f | %.2f | %.2f |\n", n,
                    c.symmetry ? "x, y" : "none", depth, threads, total, assembly, lu, total - assembly - lu, gflops,
                    pair_ns, bare, total / bare, assembly / bare);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
