#!/bin/sh
# 10^4 elastic frictionless spheres, 10^5 velocity-Verlet steps: worst relative energy error
# (docs/verification/dem.md, "Energy"). Usage: bench/dem/energy_gas.sh [BUILD_DIR]
set -e
build=${1:-build}
date
# Passive OpenMP waiting: on a shared, oversubscribed machine spinning threads lose their core at
# every barrier (measured 8× slower on 2 busy cores); on an idle machine it changes little.
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} "$build/bin/bench_dem_energy_gas" 10000 100000
