// Cost of starting a run from the fields of another (fem/fluid_state_file.hpp): reading a .vtu of
// velocity, pressure and ∂u/∂t and moving it to the run's mesh. `same` reads the file onto its own
// mesh (a copy: the baseline, file reading and checks only); `refined` moves it to a mesh with
// twice the cells per direction (build of the file's mesh, point location of every new node, P1
// interpolation). Target nodes per second; see docs/benchmarks/fluid.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "fem/fluid_output.hpp"
#include "fem/fluid_state_file.hpp"
#include "io/vtk_xml.hpp"
#include "mesh/box_mesh.hpp"

namespace fem = riley::fem;
namespace fs = std::filesystem;

namespace {

riley::mesh::Mesh box(int dim, int cells) {
  riley::mesh::BoxSpec spec;
  spec.cells = {cells, cells, cells};
  spec.split =
      dim == 2 ? riley::mesh::BoxSplit::alternating_diagonal : riley::mesh::BoxSplit::kuhn_six;
  return riley::mesh::make_box_mesh(spec);
}

// The fields file of `mesh`, written once per size into the temporary directory.
fs::path fields_file(const riley::mesh::Mesh& mesh, int dim, int cells) {
  const fs::path file = fs::temp_directory_path() / ("riley_bench_state_" + std::to_string(dim) +
                                                     "d_" + std::to_string(cells) + ".vtu");
  riley::io::UnstructuredGrid grid = fem::mesh_grid(mesh);
  std::vector<double> vector_field, scalar_field;
  for (riley::mesh::Index node = 0; node < mesh.node_count(); ++node) {
    const riley::Vec3 x = mesh.node(node);
    vector_field.insert(vector_field.end(), {std::sin(x.y()), std::cos(x.x()), x.x() * x.y()});
    scalar_field.push_back(x.x() + x.y() + x.z());
  }
  grid.point_data.push_back({"velocity", 3, vector_field});
  grid.point_data.push_back({"pressure", 1, scalar_field});
  grid.point_data.push_back({"acceleration", 3, vector_field});
  riley::io::write_vtu(file, grid);
  return file;
}

void BM_StateTransfer(benchmark::State& state, int dim, bool refined) {
  const int cells = static_cast<int>(state.range(0));
  const riley::mesh::Mesh source = box(dim, cells);
  const riley::mesh::Mesh target = refined ? box(dim, 2 * cells) : box(dim, cells);
  const fs::path file = fields_file(source, dim, cells);
  for (auto _ : state) {
    fem::FluidState s = fem::read_fluid_state(file, target);
    benchmark::DoNotOptimize(s.velocity.data());
  }
  state.SetItemsProcessed(state.iterations() * target.node_count());
  state.counters["file_nodes"] = static_cast<double>(source.node_count());
  state.counters["target_nodes"] = static_cast<double>(target.node_count());
  fs::remove(file);
}

}  // namespace

BENCHMARK_CAPTURE(BM_StateTransfer, 2d_same, 2, false)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StateTransfer, 2d_refined, 2, true)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StateTransfer, 3d_same, 3, false)->Arg(32)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StateTransfer, 3d_refined, 3, true)->Arg(32)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
