#!/usr/bin/env bash
# Meshes column.geo into column.msh (gmsh). Extra arguments go to gmsh, e.g.
#   ./mesh.sh -setnumber h 0.002 -o fine.msh
here="$(cd "$(dirname "$0")" && pwd)"
exec "$here/../../scripts/mesh_geo.sh" 3 "$here/column.geo" -algo hxt "$@"
