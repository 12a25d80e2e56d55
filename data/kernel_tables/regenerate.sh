#!/bin/sh
# Regenerates the kernel tables shipped with Riley (riley_I2t and riley_I1, m = 1 ... 20) with
# `riley kernel-fit` (thesis Sec. 3.3.2; docs/kernel-fit.md). Deterministic: seed 1, 24 random
# restarts per m. Usage, from the repository root after a Release build:
#   data/kernel_tables/regenerate.sh [path/to/riley]
# Then rebuild (the tables are compiled into riley_history) and run the tests
#   ctest -R 'KernelFit|CandelierKernelTables'.
# Run time on the 2-core AMD EPYC (docs/benchmarks/kernel-fit.md): about 12 s (i2t) plus
# 1.7 min (i1) of CPU on one core (wall time longer on a loaded machine).
set -eu
riley=${1:-build/bin/riley}
directory=$(dirname "$0")
"$riley" kernel-fit --cost i2t --exponentials 20 --restarts 24 --seed 1 --table-directory "$directory"
"$riley" kernel-fit --cost i1 --exponentials 20 --restarts 24 --seed 1 --table-directory "$directory"
