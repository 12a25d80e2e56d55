#!/usr/bin/env bash
# Throughput of particle tracking in a frozen flow on a mesh (locate + P1 interpolation + MRE step
# with the window_tail history force), with `riley run` and [simulation] type = "frozen_flow".
# Usage: bench/coupling/frozen_flow_throughput.sh RILEY CELLS SPACING [STEPS]
#   RILEY    the riley executable (e.g. build/bin/riley)
#   CELLS    box cells per side: the mesh has 6 CELLS³ tetrahedra (55: 0.998e6)
#   SPACING  injection grid spacing on the inlet x = 0 of the unit cube (0.00316: 1.0e5 particles)
#   STEPS    time steps (default 200; Δt = 1e-3 s, the particles stay inside)
# The flow is u = (1, 0.3, 0) m/s given at the nodes (a stored steady flow costs the same).
# Prints riley's summary line with particle-steps/s (wall time of the whole time loop).
set -euo pipefail
riley=$(realpath "$1"); cells=$2; spacing=$3; steps=${4:-200}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
end=$(/usr/bin/python3 -c "print($steps * 1e-3)")
cat > "$work/case.toml" <<CASE
[simulation]
type = "frozen_flow"
[time]
end = $end
step = 1e-3
[fluid]
density = 1000.0
viscosity = 1e-6
[mesh.box]
cells = [$cells, $cells, $cells]
jitter = 0.2
[fluid.flow]
type = "uniform"
velocity = [1.0, 0.3, 0.0]
[boundaries]
x_min = "inlet"
x_max = "outlet"
y_min = "wall"
y_max = "wall"
z_min = "wall"
z_max = "wall"
[forces]
gravity = [0.0, 0.0, -9.81]
drag = "schiller_naumann"
[forces.history]
method = "window_tail"
window = 0.01
[[injection]]
boundary = "x_min"
spacing = $spacing
wall_gap = 0.002
end = 1e-3
radius = 1e-4
density = 2000.0
velocity = "fluid"
[output]
counts = 0
vtp = 0
CASE
cd "$work"
/usr/bin/time -f "peak RSS %M kB, wall %e s (including mesh and locator setup)" \
  "$riley" run case.toml --output out 2>&1 | grep -v "^\s*$" | grep -E "riley:|peak"
