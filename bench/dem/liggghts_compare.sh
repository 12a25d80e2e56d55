#!/bin/sh
# Riley against LIGGGHTS 3.8 (Debian package `liggghts`, MPI) on the same settling box:
# 47 × 47 × 45 = 99 405 spheres, Hertz–Mindlin, e = 0.3, μ = 0.5, Δt = 1.2363e-5 s (the shortest
# Hertz contact at 0.5 m/s over 20 steps × 0.8, as bench_dem_settling computes it), 200 timed
# steps after 20 warm-up steps, 2 cores (Riley: 2 OpenMP threads; LIGGGHTS: 2 MPI ranks).
# Usage: bench/dem/liggghts_compare.sh [BUILD_DIR]   (LIGGGHTS is not a dependency of Riley:
# install it by hand, `apt-get install liggghts`, for this comparison only.)
set -e
build=${1:-build}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
date
grep -m1 'model name' /proc/cpuinfo
uptime
echo "== Riley (OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive})"
OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} "$build/bin/bench_dem_settling" \
  --benchmark_filter='/45/' --benchmark_counters_tabular=true
root_flag=""
[ "$(id -u)" = 0 ] && root_flag="--allow-run-as-root"
for layout in packed:0.0019998 poured:0.0022; do
  name=${layout%%:*}
  spacing=${layout#*:}
  echo "== LIGGGHTS $name (spacing $spacing m)"
  (cd "$work" && mpirun $root_flag -np 2 liggghts -in "$here/liggghts/in.settling" \
     -log "log.$name" -screen none -var layers 45 -var spacing "$spacing" \
     -var dt 1.2363e-5 -var steps 200)
  grep -E '^ +(20|220) ' "$work/log.$name" | tail -2
  grep 'Loop time' "$work/log.$name" | tail -1 |
    awk '{printf "LIGGGHTS %s: %.2f ms per step (%s s for %s steps on %s procs)\n", n, 1000*$4/$9, $4, $9, $6}' n="$name"
done
rm -rf "$work"
