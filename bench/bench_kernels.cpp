// Micro-benchmarks of the BEM kernels: wave Green function (+gradient) per evaluation, infinite
// depth (table and direct) and finite depth; Rankine panel integrals per pair; matrix assembly
// per frequency; LU GFLOP/s against the 8/3 N³ count of a complex LU.
#include "bem/green_function.hpp"
#include "bem/rankine.hpp"
#include "bem/solver.hpp"
#include "mesher/primitive_shapes.hpp"

#include <benchmark/benchmark.h>
#include <lapacke.h>

#include <complex>
#include <cstdint>
#include <random>
#include <vector>

namespace {

using namespace tethys;

struct Sample {
  double R, z, zeta;
};

std::vector<Sample> samples(double scale) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Sample> s(4096);
  for (Sample& x : s) x = {scale * 20 * u(rng), -scale * 5 * u(rng), -scale * 5 * u(rng)};
  return s;
}

void run_kernel(benchmark::State& state, const bem::WaveGreenFunction& g, const std::vector<Sample>& s) {
  std::size_t k = 0;
  for (auto _ : state) {
    const Sample& x = s[k++ & 4095];
    benchmark::DoNotOptimize(g.evaluate(x.R, x.z, x.zeta));
  }
  state.SetItemsProcessed(state.iterations());
}

void WaveGreenDeepTabulated(benchmark::State& state) {
  const auto g = bem::make_deep_water_green(0.5);
  run_kernel(state, *g, samples(1.0));
}
void WaveGreenDeepDirect(benchmark::State& state) {
  const auto g = bem::make_deep_water_green_exact(0.5);
  run_kernel(state, *g, samples(1.0));
}
void WaveGreenFiniteDepth(benchmark::State& state) {
  const auto g = bem::make_finite_depth_green_exact(0.5, 12.0);
  run_kernel(state, *g, samples(1.0));
}

// The structure-of-arrays batch the assembly calls (WaveGreenFunction::evaluate_soa), 64 points a
// call like one tile column; items are points. The samples are those of the single-point
// benchmarks above (random, so neighbours take different table regions: harder than a tile column).
void run_batch(benchmark::State& state, const bem::WaveGreenFunction& g, const std::vector<Sample>& s) {
  constexpr std::size_t batch = 64;
  std::vector<double> R(s.size()), z(s.size()), zeta(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) R[i] = s[i].R, z[i] = s[i].z, zeta[i] = s[i].zeta;
  std::vector<std::vector<double>> rows(8, std::vector<double>(batch));
  double* const out[8] = {rows[0].data(), rows[1].data(), rows[2].data(), rows[3].data(),
                          rows[4].data(), rows[5].data(), rows[6].data(), rows[7].data()};
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = (k++ * batch) % s.size();
    g.evaluate_soa(batch, R.data() + i, z.data() + i, zeta.data() + i, out);
    benchmark::DoNotOptimize(rows[0].data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * batch));
}

void WaveGreenDeepBatch(benchmark::State& state) {
  const auto g = bem::make_deep_water_green(0.5);
  run_batch(state, *g, samples(1.0));
}
void WaveGreenFiniteDepthBatch(benchmark::State& state) {
  // The per-frequency table over the samples' extent (R <= 20, z, ζ >= −5 m), depth 12 m.
  const auto g = bem::make_finite_depth_green(0.5, 12.0, bem::GreenExtent{20.0, -5.0});
  run_batch(state, *g, samples(1.0));
}

void RankinePanelIntegral(benchmark::State& state) {
  const PanelMesh mesh = make_vertical_cylinder(1.0, 2.0, 32, 16, 0, false);
  std::vector<bem::PanelEdges> edges;
  for (const Panel& p : mesh.panels) edges.push_back(bem::make_panel_edges(p));
  std::size_t i = 0, j = 7;
  for (auto _ : state) {
    benchmark::DoNotOptimize(bem::rankine_integrals(edges[j], mesh.panels[i].centroid));
    i = (i + 1) % mesh.size();
    j = (j + 3) % mesh.size();
  }
  state.SetItemsProcessed(state.iterations());
}

// One frequency of a truncated cylinder with state.range(0) panels around (and a quarter of
// that along the height): assembly + LU + forces, 6 radiation + 1 diffraction problems.
void SolveOneFrequency(benchmark::State& state) {
  const int na = static_cast<int>(state.range(0));
  const PanelMesh mesh = make_vertical_cylinder(1.0, 1.5, na, na / 4, na / 8, true);
  bem::SolverOptions options;
  options.symmetry = bem::SymmetryPlanes{false, false};
  bem::BemSolver solver(mesh, bem::Environment{}, options);
  double assembly = 0, lu = 0;
  for (auto _ : state) {
    const bem::FrequencyResult r = solver.solve(1.3, {0.0});
    assembly += r.assembly_seconds;
    lu += r.factorisation_seconds;
  }
  state.counters["panels"] = static_cast<double>(mesh.size());
  state.counters["assembly_s"] = assembly / state.iterations();
  state.counters["lu_s"] = lu / state.iterations();
}

// Bare OpenBLAS zgetrf of an N × N complex matrix: the yardstick of the solve.
void LapackZgetrf(benchmark::State& state) {
  const lapack_int n = static_cast<lapack_int>(state.range(0));
  std::vector<std::complex<double>> a(static_cast<std::size_t>(n) * n), work;
  std::vector<lapack_int> piv(n);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (auto _ : state) {
    state.PauseTiming();
    for (std::size_t k = 0; k < a.size(); ++k) a[k] = {u(rng), u(rng)};
    for (lapack_int k = 0; k < n; ++k) a[static_cast<std::size_t>(k) * n + k] += 2.0 * n;
    state.ResumeTiming();
    LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, reinterpret_cast<lapack_complex_double*>(a.data()), n, piv.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(8.0 / 3.0 * n * double(n) * n * state.iterations() / 1e9,
                                                 benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(WaveGreenDeepTabulated);
BENCHMARK(WaveGreenDeepDirect);
BENCHMARK(WaveGreenFiniteDepth);
BENCHMARK(WaveGreenDeepBatch);
BENCHMARK(WaveGreenFiniteDepthBatch);
BENCHMARK(RankinePanelIntegral);
BENCHMARK(SolveOneFrequency)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);
BENCHMARK(LapackZgetrf)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
