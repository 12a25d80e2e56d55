#!/usr/bin/env bash
# Installs the Debian 12 packages Riley needs (only those that are missing). Run as root.
# This is the one list of Riley's system dependencies.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git          # compiler and build system
  libeigen3-dev                                 # small dense linear algebra
  libfmt-dev                                    # formatting
  libtomlplusplus-dev                           # TOML case files
  libcli11-dev                                  # command line
  libgtest-dev libgmock-dev                     # tests
  libbenchmark-dev                              # benchmarks
  libpetsc-real-dev                             # sparse linear solvers (fluid)
  libopenblas0-openmp                           # optimized BLAS for PETSc/MUMPS (the reference
                                                # BLAS makes each LU factorization ~4x slower)
  gmsh                                          # meshes for the examples
  libhdf5-dev                                   # impacts, fluxes, checkpoints
  python3 python3-matplotlib python3-numpy      # plots of the examples and benchmarks
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run this script as root (or: sudo $0)" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
