// The full energy check of the DEM (docs/verification/dem.md): an elastic (e = 1), frictionless
// gas of N spheres in a box of six planes, integrated by velocity Verlet with 30 steps per
// contact, conserves kinetic + elastic energy; prints the worst |ΔE/E| over the run.
// The CI test (tests/dem/test_granular.cpp) runs 10^3 spheres for 5000 steps; this program the
// requirement's 10^4 spheres for 10^5 steps:
//   build-dem/bin/bench_dem_energy_gas 10000 100000
// (bench/dem/energy_gas.sh).
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "granular_support.hpp"

int main(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 10000;
  const long steps = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 100000;
  const auto start = std::chrono::steady_clock::now();
  const riley::dem::testing::GasResult r = riley::dem::testing::run_elastic_gas(count, steps);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "elastic gas: %zu spheres, %ld steps of %.4g s (t_c = %.4g s at the largest "
      "speed), ~%ld collisions per particle\n",
      count, steps, r.time_step, r.contact_duration, r.collisions_per_particle);
  std::printf("worst |E(t)/E(0) - 1| = %.3e   (requirement 1e-4)   wall time %.1f s\n",
              r.worst_relative_error, wall);
  return r.worst_relative_error < 1e-4 ? 0 : 1;
}
