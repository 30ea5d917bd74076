// Space-frame mesher timings (Google Benchmark): the bundled ISSC TLP at its own panelling (about
// 5,000 panels; the issue asks for under 2 s) and refined, and the Embree assignment of a foreign
// mesh. Run from the repository root (or set TETHYS_MODEL to the model file):
//   build-bench/bench/bench_mesher
#include "io/model_reader.hpp"
#include "mesher/spaceframe_mesher.hpp"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

namespace {

using namespace tethys;

SpaceFrameModel issc() {
  const char* path = std::getenv("TETHYS_MODEL");
  return io::read_model(path ? path : "meshes/issc_tlp.yaml");
}

/// Meshes the ISSC TLP with range(0) panels around the columns and a target length scaled with it
/// (32 around and 3 m: the bundled model).
void BM_MeshIssc(benchmark::State& state) {
  SpaceFrameModel model = issc();
  const int around = static_cast<int>(state.range(0));
  model.panelling.circumferential = around;
  model.panelling.target_length = 3.0 * 32 / around;
  model.panelling.surface_length = std::min(1.0, *model.panelling.target_length);
  std::size_t panels = 0;
  for (auto _ : state) {
    const SpaceFrameMesh mesh = mesh_space_frame(model);
    panels = mesh.mesh.size();
    benchmark::DoNotOptimize(panels);
  }
  state.counters["panels"] = static_cast<double>(panels);
}
BENCHMARK(BM_MeshIssc)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kMillisecond);

/// Gives the panels of the ISSC mesh (member ids cleared) back to the members with Embree.
void BM_AssignIssc(benchmark::State& state) {
  const SpaceFrameModel model = issc();
  PanelMesh mesh = mesh_space_frame(model).mesh;
  for (MemberId& id : mesh.member) id = MemberId{-1};
  for (auto _ : state) {
    const SpaceFrameMesh assigned = assign_foreign_mesh(model, mesh);
    benchmark::DoNotOptimize(assigned.mesh.member.data());
  }
  state.counters["panels"] = static_cast<double>(mesh.size());
}
BENCHMARK(BM_AssignIssc)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
