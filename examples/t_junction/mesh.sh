#!/usr/bin/env bash
# Meshes t_junction.geo with gmsh (MSH 4.1, tetrahedra) into t_junction.msh, next to this script.
# Extra arguments go to gmsh, e.g. ./mesh.sh -setnumber h 0.1 -setnumber h_junction 0.05 -o fine.msh
set -euo pipefail
cd "$(dirname "$0")"
out=t_junction.msh
args=()
while [[ $# -gt 0 ]]; do
  if [[ "$1" == "-o" ]]; then out="$2"; shift 2; else args+=("$1"); shift; fi
done
gmsh -3 -format msh41 "${args[@]}" t_junction.geo -o "$out" > "${out%.msh}.log"
echo "mesh.sh: wrote $out"
