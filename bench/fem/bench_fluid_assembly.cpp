// Assembly throughput of the fluid solver on structured box meshes: the whole assembly of the
// linearized system (element kernels, gathers, scatter into the fixed CSR pattern, and the
// projected viscous stress of the default ASGS method), elements per second, versus mesh size.
// Run with --benchmark_counters_tabular=true; see docs/benchmarks/fluid.md.
#include <benchmark/benchmark.h>

#include "fem/fluid_solver.hpp"
#include "mesh/box_mesh.hpp"

namespace fem = riley::fem;

namespace {

std::vector<fem::BoundaryCondition> walls(int dim) {
  std::vector<std::string> names = {"x_min", "x_max", "y_min", "y_max"};
  if (dim == 3) {
    names.push_back("z_min");
    names.push_back("z_max");
  }
  std::vector<fem::BoundaryCondition> bcs;
  for (const auto& n : names)
    bcs.push_back({n, fem::BoundaryType::no_slip, fem::constant_vector(0, 0, 0)});
  return bcs;
}

void BM_Assembly(benchmark::State& state, int dim, fem::ViscousResidual viscous) {
  const int cells = static_cast<int>(state.range(0));
  riley::mesh::BoxSpec spec;
  spec.cells = {cells, cells, cells};
  spec.split = dim == 2 ? riley::mesh::BoxSplit::right_diagonal : riley::mesh::BoxSplit::kuhn_six;
  const auto mesh = riley::mesh::make_box_mesh(spec);
  fem::FluidSettings settings;
  settings.rheology.viscosity = 1e-3;
  settings.viscous_residual = viscous;
  fem::FluidSolver solver(mesh, settings, walls(dim));
  solver.set_initial_velocity({fem::Expression::parse("sin(3*y)"),
                               fem::Expression::parse("cos(2*x)"), fem::Expression::parse("x*y")});
  for (auto _ : state) solver.assemble_system(0.01);
  state.SetItemsProcessed(state.iterations() * mesh.element_count());
  state.counters["elements"] = static_cast<double>(mesh.element_count());
  state.counters["nodes"] = static_cast<double>(mesh.node_count());
  state.counters["bytes_per_node"] =
      static_cast<double>(solver.memory_bytes()) / static_cast<double>(mesh.node_count());
}

}  // namespace

BENCHMARK_CAPTURE(BM_Assembly, 2d, 2, fem::ViscousResidual::projected_stress)
    ->Arg(64)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Assembly, 3d, 3, fem::ViscousResidual::projected_stress)
    ->Arg(12)
    ->Arg(24)
    ->Arg(48)
    ->Arg(56)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Assembly, 3d_plain, 3, fem::ViscousResidual::dropped)
    ->Arg(24)
    ->Arg(48)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
