#!/bin/sh
# Riley against LIGGGHTS 3.8 (Debian package `liggghts`, MPI) on the same settling box:
# 47 × 47 × 45 = 99 405 spheres, Hertz–Mindlin, e = 0.3, μ = 0.5, Δt = 1.2363e-5 s (the shortest
# Hertz contact at 0.5 m/s over 20 steps × 0.8, as bench_dem_settling computes it), 200 timed
# steps after 20 warm-up steps. For each case (`packed`, `poured`) and each core count (1, 2) the
# two codes run back to back: Riley on N OpenMP threads (OMP_WAIT_POLICY=passive unless set),
# LIGGGHTS on N MPI ranks. The load (`uptime`) is printed before each pair; the table at the end
# gives the wall time per step of both and the ratio LIGGGHTS / Riley (> 1: Riley faster).
# Usage: bench/dem/liggghts_compare.sh [BUILD_DIR [REPEATS]]   (LIGGGHTS is not a dependency of
# Riley: install it by hand, `apt-get install liggghts`, for this comparison only.)
set -e
build=${1:-build}
repeats=${2:-1}
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
date
grep -m1 'model name' /proc/cpuinfo
root_flag=""
[ "$(id -u)" = 0 ] && root_flag="--allow-run-as-root"
table="$work/table"
: > "$table"
riley_ms() {  # case (Packed|Poured), threads -> wall ms per step
  OMP_NUM_THREADS=$2 OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive} "$build/bin/bench_dem_settling" \
    --benchmark_filter="$1/45/" --benchmark_format=csv 2>/dev/null |
    awk -F, '/BM_/ {print $3}'
}
liggghts_ms() {  # spacing, ranks -> wall ms per step
  (cd "$work" && mpirun $root_flag -np "$2" liggghts -in "$here/liggghts/in.settling" \
     -log log -screen none -var layers 45 -var spacing "$1" -var dt 1.2363e-5 -var steps 200)
  grep 'Loop time' "$work/log" | tail -1 | awk '{printf "%.3f\n", 1000*$4/$9}'
}
for run in $(seq "$repeats"); do
  for layout in Packed:0.0019998 Poured:0.0022; do
    name=${layout%%:*}
    spacing=${layout#*:}
    for cores in 1 2; do
      load=$(uptime | sed 's/.*load average: //')
      r=$(riley_ms "$name" "$cores")
      l=$(liggghts_ms "$spacing" "$cores")
      echo "run $run $name $cores core(s): Riley $r ms, LIGGGHTS $l ms per step (load $load)"
      echo "$run $name $cores $r $l $load" >> "$table"
    done
  done
done
echo
echo "| run | case | cores | Riley (ms/step) | LIGGGHTS (ms/step) | LIGGGHTS / Riley | load before |"
echo "|---|---|---|---|---|---|---|"
awk '{printf "| %s | %s | %s | %.2f | %.2f | %.2f | %s %s %s |\n", $1, tolower($2), $3, $4, $5, $5/$4, $6, $7, $8}' "$table"
rm -rf "$work"
