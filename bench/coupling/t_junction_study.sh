#!/usr/bin/env bash
# The T-junction bubble-trapping study (thesis §4.6, Eq. 4.101, Figs. 4.11 and 4.14).
# Usage: bench/coupling/t_junction_study.sh RILEY [WORK_DIR] [MESH]
#   RILEY     the riley executable (a Release build, e.g. build/bin/riley)
#   WORK_DIR  where the flow and particle runs go (default examples/t_junction/out)
#   MESH      "default" (t_junction.msh, flow.toml; the default) or "fine" (t_junction_fine.msh:
#             h_junction = 0.05, flow_fine.toml with ILU-GMRES)
# Steps (each skipped when its output exists):
#   1. mesh: examples/t_junction/mesh.sh (t_junction.msh, 21,906 nodes, 105,123 tetrahedra)
#   2. steady Re = 400 flow: riley run examples/t_junction/flow.toml       -> WORK_DIR/flow
#   3. bubbles, a/L = 0.01, 0.02, 0.03, 0.04, no history, and a/L = 0.03 with the window_tail
#      history force: riley run examples/t_junction/bubbles.toml --set ... -> WORK_DIR/a<radius>_<method>
#      and the control: neutrally buoyant particles (a = 0.01, ρ_p = ρ_f) -> WORK_DIR/tracer_a0.01_rho1.0
#      time step 0.4 τ, τ = 2 ρ_p a²/(9 ρ_f ν) the drag response time without added mass
#   4. checks of the flow (fluxes, reversed flow in the outlet branches) and P(z_init):
#      WORK_DIR/flow_check.txt, WORK_DIR/trapping.csv, docs/figures/t_junction[_fine]_trapping.png
#   5. residence times in the trap region and paths: WORK_DIR/residence.txt, paths.txt,
#      docs/figures/t_junction[_fine]_paths.png
# Runs one process at a time with OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} for the particles.
set -euo pipefail
riley=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
example="$root/examples/t_junction"
work=$(realpath -m "${2:-$example/out}")
mkdir -p "$work"
py=/usr/bin/python3

variant=${3:-default}
if [[ "$variant" == fine ]]; then
  mesh=t_junction_fine.msh flow_case=flow_fine.toml title_mesh="286k tetrahedra (h = 0.15, 0.05 near the junction)"
  [[ -f "$example/$mesh" ]] || "$example/mesh.sh" -setnumber h_junction 0.05 -o "$mesh"
else
  mesh=t_junction.msh flow_case=flow.toml title_mesh="105k tetrahedra (h = 0.15, 0.075 near the junction)"
  [[ -f "$example/$mesh" ]] || "$example/mesh.sh"  # h = 0.15, h_junction = 0.075
fi
figures="$root/docs/figures/t_junction"
[[ "$variant" == fine ]] && figures="$root/docs/figures/t_junction_fine"

flow_vtu="$work/flow/fluid/fluid_00000000.vtu"
if [[ ! -f "$flow_vtu" ]]; then
  /usr/bin/time -f "flow: wall %e s, peak RSS %M kB" \
    env OMP_NUM_THREADS=2 "$riley" run "$example/$flow_case" --output "$work/flow" 2>&1 | tee "$work/flow.log"
fi
"$py" "$here/t_junction_flow_check.py" "$flow_vtu" | tee "$work/flow_check.txt"

run_bubbles() {  # radius history_method [density]
  local a=$1 method=$2 rho=${3:-0.15} dir="$work/a${1}_${2}"
  [[ -n "${3:-}" ]] && dir="$work/tracer_a${1}_rho${3}"
  [[ -f "$dir/particles.csv" ]] && return 0
  local dt vtp
  dt=$("$py" -c "print(f'{0.4 * 2 * $rho * $a**2 / (9 * 0.0025):.3g}')")
  vtp=$("$py" -c "print(max(1, round(0.5 / $dt)))")  # a VTP file every 0.5 time units
  /usr/bin/time -f "a = $a, history $method: wall %e s, peak RSS %M kB" \
    env OMP_NUM_THREADS="${OMP_NUM_THREADS:-1}" "$riley" run "$example/bubbles.toml" \
      --output "$dir" --set "mesh.file=$mesh" --set "flow.file=$flow_vtu" \
      --set "injection[0].radius=$a" \
      --set "time.step=$dt" --set "output.vtp=$vtp" --set "forces.history.method=$method" \
      --set "injection[0].density=$rho" \
      2>&1 | grep -E "riley:|wall" | tee "$dir.log"
}
for a in 0.01 0.02 0.03 0.04; do run_bubbles "$a" none; done
run_bubbles 0.03 window_tail
run_bubbles 0.01 none 1.0  # control: neutrally buoyant tracers (ρ_p = ρ_f) follow the fluid

mkdir -p "$root/docs/figures"
"$py" "$here/t_junction_trapping.py" --csv "$work/trapping.csv" \
  --png "${figures}_trapping.png" \
  --title "T-junction, Re = 400, steady flow on $title_mesh, bubbles rho_p/rho_f = 0.15" \
  a0.01="$work/a0.01_none" a0.02="$work/a0.02_none" a0.03="$work/a0.03_none" \
  a0.04="$work/a0.04_none" a0.03_history="$work/a0.03_window_tail" \
  tracer_a0.01="$work/tracer_a0.01_rho1.0" | tee "$work/trapping.txt"
# Residence times in the trap region (from the VTP series) and paths of particles that stay.
for run in a0.01_none a0.02_none a0.03_none a0.04_none a0.03_window_tail tracer_a0.01_rho1.0; do
  echo "$run:"
  "$py" "$here/t_junction_paths.py" "$work/$run" --count 0 | tail -1
done | tee "$work/residence.txt"
"$py" "$here/t_junction_paths.py" "$work/a0.03_none" --count 8 \
  --png "${figures}_paths.png" | tee "$work/paths.txt"
# Bubbles and tracers released on the axes of the outlet vortices (x = 1.25, z = ±0.2).
"$py" "$here/t_junction_core_release.py" "$riley" "$flow_vtu" "$example/$mesh" "$work" 2>/dev/null \
  | tee "$work/core_release.txt"
