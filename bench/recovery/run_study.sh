#!/usr/bin/env bash
# The full recovery study of thesis §4.4.2 (Figs. 4.5–4.6): both fields, the three mesh families,
# every method, then the plots and the table of docs/verification/recovery.md.
#   bench/recovery/run_study.sh [BUILD_DIR]      (default build-mesh; 1.5–2 h on one idle core)
# Writes docs/verification/recovery/<field>_<family>.csv, recovery_<field>.png and orders.md.
# One exception: FFC on the regular meshes needs many CG iterations (O(n) on the Kuhn meshes:
# ≈ 770 per solve at n = 32 for the Ethier field) and the Ethier field needs 12 solves per pass
# (sines: 4, its u₂ = u₃ = 0), so for the Ethier field FFC stops at n = 32 on the two regular
# families (n = 64 would take about an hour each); the other methods run n = 64.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build-mesh}
out=docs/verification/recovery
mkdir -p "$out"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
study="$build/bin/recovery_study"
for field in sines ethier; do
  "$study" --field "$field" --family irregular --levels 8,12,16,24,32,48 --out "$out/${field}_irregular.csv"
  for family in regular_conformal regular_nonconformal; do
    csv="$out/${field}_${family}.csv"
    if [ "$field" = sines ]; then
      "$study" --field "$field" --family "$family" --levels 8,16,32,64 --out "$csv"
    else
      "$study" --field "$field" --family "$family" --levels 8,16,32 --out "$csv"
      "$study" --field "$field" --family "$family" --levels 64 --methods standard,l2,ppr --out "$csv.64"
      tail -n +2 "$csv.64" >> "$csv" && rm "$csv.64"
    fi
  done
done
/usr/bin/python3 bench/recovery/plot_study.py "$out"
