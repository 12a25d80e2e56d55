#!/usr/bin/env bash
# Schäfer & Turek (1996) 2D-2 (Re = 100, periodic) computed by an independent code: OpenFOAM's
# pimpleFoam (finite volumes, second order in space and time) on the geometry of Riley's
# examples/schaefer_turek/channel_2d.geo, meshed with the same sizes (openfoam_cylinder/
# channel_3d.geo: the 2D mesh recombined into quadrilaterals and extruded by one cell layer).
# The force on the cylinder is written every step and converted to Riley's forces.csv
# (t,boundary,fx,fy,fz per metre of depth), which schaefer_turek_periods.py evaluates per
# lift period, exactly as for Riley's runs.
#   Case: bench/fem/openfoam_cylinder/ (parabolic inflow Um = 1.5 m/s at the inlet face centres,
#   zero-gradient velocity and p = 0 at the outlet, no-slip walls and cylinder, ν = 1e-3 m²/s;
#   backward time, central differences, PIMPLE; Δt adjusted to Courant number CO).
#
# Usage: bench/fem/openfoam_cylinder.sh OUT_DIR h_cylinder h_wake h_far [end]
#   end          last time (s, default 8)
#   environment: RAMP_LENGTH (channel_2d.geo's, default 0.6), CO (maximum Courant number,
#                default 1), QUADS (1: quadrilaterals, default; 0: Riley's triangles, prisms),
#                MAP_FROM="CASE_DIR TIME": start at TIME from the fields of an earlier run
#                (mapFields onto this mesh) instead of from rest
# OpenFOAM is not a dependency of Riley: install it by hand (`apt-get install openfoam`, Debian's
# OpenFOAM v1912) for this comparison only. Writes OUT_DIR/case (the OpenFOAM case, its logs),
# OUT_DIR/forces.csv and OUT_DIR/periods.txt, also when pimpleFoam is interrupted (then the exit
# status is pimpleFoam's).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
template="$here/openfoam_cylinder"
(( $# == 4 || $# == 5 )) || { echo "usage: openfoam_cylinder.sh OUT_DIR h_cylinder h_wake h_far [end]" >&2; exit 2; }
out="$(mkdir -p "$1" && realpath "$1")"
h_cylinder="$2"; h_wake="$3"; h_far="$4"; end="${5:-8}"
ramp="${RAMP_LENGTH:-0.6}"; co="${CO:-1}"; quads="${QUADS:-1}"
depth=0.01  # m, the one cell layer; forces are divided by it
positive() {  # NAME VALUE: VALUE is a number > 0
  if ! awk -v v="$2" 'BEGIN {exit !(v ~ /^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$/ && v + 0 > 0)}'; then
    echo "openfoam_cylinder.sh: $1 = '$2': expected a number > 0" >&2
    exit 2
  fi
}
positive h_cylinder "$h_cylinder"; positive h_wake "$h_wake"; positive h_far "$h_far"
positive end "$end"; positive RAMP_LENGTH "$ramp"; positive CO "$co"
[[ "$quads" == 0 || "$quads" == 1 ]] || { echo "openfoam_cylinder.sh: QUADS = '$quads': expected 0 or 1" >&2; exit 2; }
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
command -v pimpleFoam > /dev/null || { echo "openfoam_cylinder.sh: pimpleFoam not found (apt-get install openfoam)" >&2; exit 1; }

case="$out/case"
start=0
if [[ -n "${MAP_FROM:-}" ]]; then
  read -r source start <<< "$MAP_FROM"
  positive "MAP_FROM's TIME" "${start:-}"
  [[ -f "$source/$start/U" && -f "$source/$start/p" ]] || {
    echo "openfoam_cylinder.sh: MAP_FROM = '$MAP_FROM': expected an OpenFOAM case directory and one of its written times (no $source/$start/U or p)" >&2; exit 2; }
  source="$(realpath "$source")"
  [[ "$source" != "$case" ]] || { echo "openfoam_cylinder.sh: MAP_FROM names OUT_DIR/case, which this run replaces: copy it elsewhere first" >&2; exit 2; }
fi
rm -rf "$case" && cp -r "$template" "$case"
# The first Δt is 0.0002 s (then adjusted to CO), and Δt never exceeds 0.002 s.
sed -i "s/@END@/$end/g; s/@CO@/$co/g; s/@DT@/0.0002/g" "$case/system/controlDict"
cp "$here/../../examples/schaefer_turek/channel_2d.geo" "$case/"
gmsh -3 -format msh22 -setnumber h_cylinder "$h_cylinder" -setnumber h_wake "$h_wake" \
  -setnumber h_far "$h_far" -setnumber ramp_length "$ramp" -setnumber QUADS "$quads" \
  -setnumber depth "$depth" "$case/channel_3d.geo" -o "$case/channel_3d.msh" > "$case/gmsh.log" 2>&1 \
  || { echo "openfoam_cylinder.sh: gmsh failed (see $case/gmsh.log)" >&2; exit 1; }
cd "$case"
gmshToFoam channel_3d.msh > gmshToFoam.log 2>&1 \
  || { echo "openfoam_cylinder.sh: gmshToFoam failed (see $case/gmshToFoam.log)" >&2; exit 1; }
foamDictionary constant/polyMesh/boundary -entry entry0/frontAndBack/type -set empty > /dev/null
for patch in walls cylinder; do
  foamDictionary constant/polyMesh/boundary -entry "entry0/$patch/type" -set wall > /dev/null
done
checkMesh > checkMesh.log 2>&1 || { echo "openfoam_cylinder.sh: checkMesh failed (see $case/checkMesh.log)" >&2; exit 1; }
echo "uniform (0 0 0)" > 0/inlet_profile  # a placeholder until the face centres are known
postProcess -func writeCellCentres -time 0 > writeCellCentres.log 2>&1
/usr/bin/python3 "$here/openfoam_cylinder_inlet.py" "$case"
rm -f 0/C 0/Cx 0/Cy 0/Cz
if [[ -n "${MAP_FROM:-}" ]]; then
  cp -r 0 "$start"
  sed -i "s/^startFrom .*/startFrom         startTime;/; s/^startTime .*/startTime         $start;/" system/controlDict
  mapFields "$source" -sourceTime "$start" -consistent > mapFields.log 2>&1 \
    || { echo "openfoam_cylinder.sh: mapFields failed (see $case/mapFields.log)" >&2; exit 1; }
  # The mapped inlet values are interpolated: put the exact profile back.
  foamDictionary "$start/U" -entry boundaryField/inlet/value -set "$(tr '\n' ' ' < 0/inlet_profile)" > /dev/null
fi
cells=$(awk '/cells:/ {print $2; exit}' checkMesh.log)
echo "$(date -u +%FT%TZ) pimpleFoam: $cells cells, t = $start → $end s, Co ≤ $co (load $(uptime | sed 's/.*load average: //'))"
begin=$(date +%s)
status=0
OMP_NUM_THREADS=1 pimpleFoam > pimpleFoam.log 2>&1 || status=$?  # interrupted: keep what it wrote
echo "pimpleFoam: $(( $(date +%s) - begin )) s, $(grep -c '^Time = ' pimpleFoam.log) steps, exit $status"
# force.dat rows: time (total) (pressure) (viscous); forces.csv: per metre of depth.
awk -v depth="$depth" 'BEGIN {print "t,boundary,fx,fy,fz"}
  !/^#/ {gsub(/[()]/, ""); printf "%s,cylinder,%.12g,%.12g,%.12g\n", $1, $2 / depth, $3 / depth, $4 / depth}' \
  postProcessing/forces/"$start"/force.dat > "$out/forces.csv.tmp"
mv "$out/forces.csv.tmp" "$out/forces.csv"
# Leave out the start: 1 s of a run from rest (the impulsive start's force spikes), the first
# 0.05 s after mapped fields (the projection of the mapped field).
from=$(awk -v s="$start" 'BEGIN {print (s == 0) ? 1 : s + 0.05}')
/usr/bin/python3 "$here/schaefer_turek_periods.py" "$out/forces.csv" --from "$from" \
  | tee "$out/periods.txt" | tail -4
exit "$status"
