#!/usr/bin/python3
"""Can the T-junction flow hold bubbles on the axes of its outlet vortices? (thesis §4.6; the
trapping of Vigolo et al. 2014 is on these axes, in the vortex-breakdown bubble.)

Usage: /usr/bin/python3 bench/coupling/t_junction_core_release.py RILEY FLOW_VTU MESH WORK_DIR

Releases 100 particles in two small cubes of
side 0.1 L centred on the vortex axes of the right outlet branch, (1.25, 0, ±0.2) — where the
axial velocity of the h_junction = 0.05 flow has its deficit — once as bubbles (a = 0.04,
ρ_p/ρ_f = 0.15, the forces of bubbles.toml) and once as neutrally buoyant particles, and prints
when and where they leave. A flow with a breakdown bubble (a stagnation point on the axis) would
hold the bubbles and not the tracers; without it both are carried out of the branch.
"""
import csv
import os
import subprocess
import sys

import numpy as np

CASE = '''[simulation]
type = "frozen_flow"
[time]
end = 30.0
step = {dt}
[fluid]
density = 1.0
viscosity = 0.0025
[mesh]
file = "{mesh}"
[flow]
file = "{flow}"
[boundaries]
inlet = "inlet"
outlet_left = "outlet"
outlet_right = "outlet"
wall = "wall"
[forces]
gravity = [0.0, 0.0, 0.0]
drag = "schiller_naumann"
undisturbed_flow = true
added_mass = false
[forces.history]
method = "none"
[[particles.release]]
positions = [
  {positions}]
radius = {radius}
density = {density}
[output]
counts = 100
vtp = 0
'''


def main():
    riley, flow, mesh, work = (os.path.abspath(a) for a in sys.argv[1:5])
    os.makedirs(work, exist_ok=True)
    rng = np.random.default_rng(1)
    points = [[1.25 + rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), zc + rng.uniform(-0.05, 0.05)]
              for zc in (0.2, -0.2) for _ in range(50)]
    positions = ",\n  ".join("[%.5f, %.5f, %.5f]" % tuple(p) for p in points)
    radius = 0.04
    for name, density in (("bubbles", 0.15), ("tracers", 1.0)):
        dt = 0.4 * 2 * density * radius**2 / (9 * 0.0025)  # 0.4 τ, as in t_junction_study.sh
        case = os.path.join(work, f"core_{name}.toml")
        open(case, "w").write(CASE.format(dt=f"{dt:.3g}", mesh=mesh, flow=flow, positions=positions,
                                          radius=radius, density=density))
        out = os.path.join(work, f"core_{name}")
        subprocess.run([riley, "run", case, "--output", out], check=True,
                       stdout=subprocess.DEVNULL, env={**os.environ, "OMP_NUM_THREADS": "1"})
        rows = list(csv.DictReader(open(os.path.join(out, "particles.csv"))))
        status = [r["status"] for r in rows]
        t = np.array([float(r["t"]) for r in rows if r["status"] == "exited"])
        where = [r["boundary"] for r in rows if r["status"] == "exited"]
        held = sum(1 for r in rows if r["status"] == "inside" and abs(float(r["x"])) <= 3)
        print(f"{name} (a = {radius}, rho_p/rho_f = {density}): {len(rows)} released at "
              f"x = 1.25 on the vortex axes; exited {status.count('exited')} "
              f"(outlet_right {where.count('outlet_right')}, outlet_left "
              f"{where.count('outlet_left')}) at t = {t.min():.2f} … {t.max():.2f} (median "
              f"{np.median(t):.2f}); deposited {status.count('deposited')}; "
              f"in the trap region at t = 30: {held}")


if __name__ == "__main__":
    main()
