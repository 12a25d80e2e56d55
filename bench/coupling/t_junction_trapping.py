#!/usr/bin/python3
"""Trapping probability P(z_init) of the T-junction bubble runs (thesis §4.6.2, Eq. 4.101).

Usage:
  /usr/bin/python3 bench/coupling/t_junction_trapping.py --csv OUT.csv [--png OUT.png]
      --interval 1 --start 0 --end-time 31.42 LABEL=RUN_DIR ...
  LABEL is "a=0.02,history=none" (any text; the radius and the history method are read from
  RUN_DIR/case.resolved.toml anyway), RUN_DIR a `riley run` frozen_flow output directory.

Definitions (thesis Eq. 4.101): the trap region Ω_trap is the main tube between the cross-sections
x = -3 L and x = +3 L (|x| ≤ 3, y ≥ -L/2: the part of the T above the inlet branch). For a cut-off
injection time t_c, N = the particles injected before t_c, N_trap = those of them that are inside
Ω_trap at the end of the run, P = N_trap/N. z_init = |z0|/L, the distance of the release point
from the plane z = 0 that contains the axes of the tubes. Two cut-offs are reported:
  * t_c = T_final - 14 (the caption of thesis Fig. 4.11: only particles that stayed more than 14
    characteristic times in the domain count);
  * t_c = 26 (thesis Table 4.3, T_inj,max).
  * t_c = 10 (particles that stayed at least ~21 time units: a stricter test of trapping).
No sampling error is given: the flow is steady and the injections deterministic, so every
injection from the same grid point has the same fate (up to the end-time cut); P is the fraction
of the grid points of a z_init row whose particles stay, and its uncertainty is the resolution of
the injection grid (spacing 0.05 L), not a binomial one.

Injection times are recovered from the store order of particles.csv (the runner writes the rows
sorted by release time, each grid injection releasing the same points): row k belongs to
injection k // n with n = rows/injections, checked by comparing the release points of
consecutive injections.
"""
import argparse
import csv
import os
import re

import numpy as np

TRAP_HALF_LENGTH = 3.0  # thesis §4.6.2: cross-sections at ±3 L from the symmetry plane x = 0
MAIN_TUBE_BOTTOM = -0.5  # y ≥ -L/2: the main tube (the inlet branch is y < -L/2)


def resolved_value(run_dir, key, section):
    text = open(os.path.join(run_dir, "case.resolved.toml")).read()
    block = re.search(r"^\[\[?" + re.escape(section) + r"\]?\]\s*$(.*?)(?=^\[|\Z)", text,
                      re.M | re.S)
    m = re.search(r"^" + key + r"\s*=\s*(.+)$", block.group(1), re.M)
    return m.group(1).strip().strip('"')


def read_particles(run_dir):
    rows = list(csv.DictReader(open(os.path.join(run_dir, "particles.csv"))))
    status = np.array([r["status"] for r in rows])
    x = np.array([[float(r[k]) for k in ("x", "y", "z")] for r in rows])
    x0 = np.array([[float(r[k]) for k in ("x0", "y0", "z0")] for r in rows])
    boundary = np.array([r["boundary"] for r in rows])
    radii = np.array([float(r["radius"]) for r in rows])
    return status, x, x0, boundary, radii


def wall_distance(x):
    """Distance of the points x (n, 3) from the wall of the T (two tubes of radius L/2: the main
    tube along x, the inlet branch along y < 0), positive inside: max of the distances inside
    either tube (exact away from the line where the tubes meet, an upper bound near it)."""
    d_main = 0.5 - np.hypot(x[:, 1], x[:, 2])
    d_inlet = np.where(x[:, 1] <= 0.0, 0.5 - np.hypot(x[:, 0], x[:, 2]), -np.inf)
    return np.maximum(d_main, d_inlet)


def injection_index(x0, injections):
    n = len(x0) // injections
    if n * injections != len(x0):
        raise SystemExit(f"{len(x0)} particles are not {injections} equal injections")
    k = np.arange(len(x0)) // n
    if not np.allclose(x0[n:], x0[:-n]):
        raise SystemExit("consecutive injections do not release the same points")
    return k, n


def study(run_dir, start, interval, injections, end_time):
    status, x, x0, boundary, radii = read_particles(run_dir)
    k, per_injection = injection_index(x0, injections)
    release_time = start + interval * k
    trapped = ((status == "inside") & (np.abs(x[:, 0]) <= TRAP_HALF_LENGTH)
               & (x[:, 1] >= MAIN_TUBE_BOTTOM))
    # Particles whose centre is closer to the wall than their radius touch it: the runner's walls
    # only capture a centre that crosses them (no DEM contact), and near a no-slip wall the
    # centre of a particle pushed against it stalls there. They are counted apart.
    radius = np.array(radii)
    touching = trapped & (wall_distance(x) < radius)
    z_init = np.round(np.abs(x0[:, 2]), 6)
    out = {"per_injection": per_injection, "total": len(x0),
           "trapped_all": int(trapped.sum()), "touching_all": int(touching.sum()),
           "exited_left": int(np.sum((status == "exited") & (boundary == "outlet_left"))),
           "exited_right": int(np.sum((status == "exited") & (boundary == "outlet_right"))),
           "deposited": int(np.sum(status == "deposited")),
           "inside": int(np.sum(status == "inside")), "lost": int(np.sum(status == "lost")),
           "rows": []}
    for cut_name, cut in (("Tfinal-14", end_time - 14.0), ("26", 26.0), ("10", 10.0)):
        counted = release_time < cut
        for z in np.unique(z_init):
            sel = counted & (z_init == z)
            n = int(sel.sum())
            n_trap = int((sel & trapped).sum())
            n_free = n_trap - int((sel & touching).sum())
            p = n_trap / n if n else float("nan")
            p_free = n_free / n if n else float("nan")
            out["rows"].append((cut_name, cut, float(z), n, n_trap, p, n_free, p_free))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csv", required=True)
    ap.add_argument("--png")
    ap.add_argument("--start", type=float, default=0.0)
    ap.add_argument("--interval", type=float, default=1.0)
    ap.add_argument("--injections", type=int, default=27)
    ap.add_argument("--end-time", type=float, default=31.42)
    ap.add_argument("--title", default="")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    results = []
    for spec in args.runs:
        label, run_dir = spec.split("=", 1)[0], spec.split("=", 1)[1]
        radius = float(resolved_value(run_dir, "radius", "injection"))
        history = resolved_value(run_dir, "method", "forces.history")
        r = study(run_dir, args.start, args.interval, args.injections, args.end_time)
        results.append((label, radius, history, r))
        print(f"{label}: a = {radius}, history = {history}: {r['total']} particles "
              f"({r['per_injection']} per injection), at the end: {r['trapped_all']} in the trap "
              f"region ({r['touching_all']} of them touching the wall), {r['inside'] - r['trapped_all']} elsewhere inside, exited left "
              f"{r['exited_left']} / right {r['exited_right']}, deposited {r['deposited']}, "
              f"lost {r['lost']}")
    with open(args.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["radius", "history", "cutoff", "cutoff_time", "z_init", "injected",
                    "trapped", "P", "trapped_off_wall", "P_off_wall"])
        for _, radius, history, r in results:
            for row in r["rows"]:
                w.writerow([radius, history, row[0], f"{row[1]:.2f}", f"{row[2]:.4f}", row[3],
                            row[4], f"{row[5]:.5f}", row[6], f"{row[7]:.5f}"])
    for label, radius, history, r in results:
        rows = [row for row in r["rows"] if row[0] == "Tfinal-14"]
        best = max(rows, key=lambda row: row[5])
        total_n = sum(row[3] for row in rows)
        total_trap = sum(row[4] for row in rows)
        total_free = sum(row[6] for row in rows)
        best_free = max(rows, key=lambda row: row[7])
        print(f"{label}: t_c = {rows[0][1]:.2f}: P over all z_init = {total_trap}/{total_n} = "
              f"{total_trap / total_n:.4f}; max P = {best[5]:.4f} at z_init = {best[2]:.3f}; "
              f"off the wall: {total_free}/{total_n} = {total_free / total_n:.4f}, max "
              f"{best_free[7]:.4f} at z_init = {best_free[2]:.3f}")
    if args.png:
        plot(results, args.png, args.title)


def plot(results, png, title):
    """Left: P(z_init) per radius without history (like thesis Fig. 4.11); right: the runs with
    and without history for the radii that have both (like Fig. 4.14), and the tracer control
    (label starting with "tracer"). Off-wall P, t_c = T - 14; the dotted line of the same colour
    counts the wall-touching particles too."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    with_history = {radius for _, radius, history, _ in results if history != "none"}
    for ax, panel in zip(axes, ("radii", "history")):
        for label, radius, history, r in results:
            if panel == "history" and radius not in with_history:
                continue
            if panel == "radii" and history != "none":
                continue
            if panel == "history" and label.startswith("tracer"):
                continue
            rows = [row for row in r["rows"] if row[0] == "Tfinal-14"]
            z = [row[2] for row in rows]
            name = f"tracers a/L = {radius:g}, rho_p = rho_f" if label.startswith("tracer") else f"a/L = {radius:g}" + (", no history" if panel == "history" and history == "none"
                                         else "" if history == "none" else f", history {history}")
            line, = ax.plot(z, [row[7] for row in rows], "-o" if history == "none" else "--s",
                            ms=4, label=name)
            ax.plot(z, [row[5] for row in rows], ":", lw=1, color=line.get_color())
        ax.set_xlabel(r"$z_{init}/L$ (release distance from the plane of the tube axes)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    axes[0].set_ylabel(r"trapping probability $P$ (Eq. 4.101), particles off the wall")
    axes[0].set_title("radii (history off)", fontsize=9)
    axes[1].set_title("history force on / off", fontsize=9)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=130)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
