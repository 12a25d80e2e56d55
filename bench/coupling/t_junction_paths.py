#!/usr/bin/python3
"""Paths of the particles that stay in the T-junction trap region (thesis §4.6.2), from the VTP
series of a `riley run` frozen_flow output directory (the particles' id and position every
output.vtp steps).

Usage: /usr/bin/python3 bench/coupling/t_junction_paths.py RUN_DIR [--png OUT.png] [--count 6]
       [--before 10]

Picks the particles released before time --before that are, at the end, in the trap region
|x| ≤ 3, y ≥ -1/2 and off the wall (the definitions of t_junction_trapping.py), and prints for each
its release point, the range of x it covers after entering the main tube, the number of times
its axial velocity changes sign there (recirculation), and its distance from the plane z = 0.
With --png, draws the paths in the x–y and x–z planes.
"""
import argparse
import glob
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from t_junction_trapping import (injection_index, read_particles,  # noqa: E402
                                 wall_distance)
from vtu_raw import read_arrays  # noqa: E402


def series(run_dir):
    pvd = ET.parse(os.path.join(run_dir, "particles.pvd")).getroot()
    for ds in pvd.iter("DataSet"):
        yield float(ds.get("timestep")), os.path.join(run_dir, ds.get("file"))


def residence_summary(run_dir, ids, status, x, radii, least=14.0, near=0.05):
    """Residence time in the trap region of the particles that are in it at the end: the time
    since they last entered it (sampled at the VTP times). Prints how many stayed at least
    `least` time units, and how many of those end farther than `near` from the wall."""
    entered = {}
    inside_before = set()
    last_t = 0.0
    for t, f in series(run_dir):
        a = read_arrays(f)
        p = a["Points"]
        in_trap = (np.abs(p[:, 0]) <= 3) & (p[:, 1] >= -0.5)
        now = set(int(i) for i in a["id"][in_trap])
        for i in now - inside_before:
            entered[i] = t
        inside_before = now
        last_t = t
    trap = (status == "inside") & (np.abs(x[:, 0]) <= 3) & (x[:, 1] >= -0.5)
    res = np.array([last_t - entered.get(int(i), last_t) for i in ids[trap]])
    d = wall_distance(x[trap])
    long_stay = res >= least
    print(f"residence in the trap region (VTP samples up to t = {last_t:.2f}): {trap.sum()} "
          f"particles in it at the end, {long_stay.sum()} of them for >= {least:g}; of those "
          f"{np.sum(long_stay & (d < radii[trap]))} touch the wall, "
          f"{np.sum(long_stay & (d >= radii[trap]) & (d < near))} are within {near:g} of it, "
          f"{np.sum(long_stay & (d >= near))} are farther from it")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("run_dir")
    ap.add_argument("--png")
    ap.add_argument("--count", type=int, default=6)
    ap.add_argument("--before", type=float, default=10.0)
    ap.add_argument("--injections", type=int, default=27)
    args = ap.parse_args()
    status, x, x0, _, radii = read_particles(args.run_dir)
    k, _ = injection_index(x0, args.injections)
    ids = np.array([int(r.split(",", 1)[0]) for r in
                    open(os.path.join(args.run_dir, "particles.csv")).read().splitlines()[1:]])
    stay = ((status == "inside") & (np.abs(x[:, 0]) <= 3) & (x[:, 1] >= -0.5)
            & (wall_distance(x) >= radii) & (k < args.before))
    chosen = ids[stay]
    # one particle per distinct release point, up to --count
    _, first = np.unique(np.round(x0[stay], 6), axis=0, return_index=True)
    chosen = chosen[np.sort(first)][:args.count]
    paths = {i: [] for i in chosen}
    for t, f in series(args.run_dir):
        a = read_arrays(f)
        where = {int(i): j for j, i in enumerate(a["id"])}
        for i in chosen:
            if int(i) in where:
                j = where[int(i)]
                paths[i].append((t, *a["Points"][j], *a["velocity"][j]))
    print(f"{stay.sum()} particles released before t = {args.before} stay off the wall in the "
          f"trap region; paths of {len(chosen)} (one per release point):")
    for i in chosen:
        p = np.array(paths[i])
        if len(p) == 0:
            continue
        main_tube = p[:, 2] >= -0.5
        q = p[main_tube]
        axial = np.sign(q[:, 0]) * q[:, 4]
        flips = int(np.sum(np.diff(np.sign(axial)) != 0))
        j = int(np.where(ids == i)[0][0])
        print(f"id {i}: released at ({x0[j, 0]:+.2f}, {x0[j, 2]:+.2f}) (x, z) at t = "
              f"{p[0, 0]:.1f}, enters the main tube at t = {q[0, 0]:.1f}; there x in "
              f"[{q[:, 1].min():+.2f}, {q[:, 1].max():+.2f}], |z| in [{np.abs(q[:, 3]).min():.2f}, "
              f"{np.abs(q[:, 3]).max():.2f}], y in [{q[:, 2].min():+.2f}, {q[:, 2].max():+.2f}], "
              f"outward axial velocity changes sign {flips} times in {len(q)} samples")
    residence_summary(args.run_dir, ids, status, x, radii)
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
        for i in chosen:
            p = np.array(paths[i])
            p = p[p[:, 2] >= -1.5]
            axes[0].plot(p[:, 1], p[:, 2], lw=0.8)
            axes[1].plot(p[:, 1], p[:, 3], lw=0.8)
        for ax, lab in zip(axes, ("y", "z")):
            ax.set_xlabel("x / L")
            ax.set_ylabel(f"{lab} / L")
            ax.axvline(-3, color="k", lw=0.5, ls="--")
            ax.axvline(3, color="k", lw=0.5, ls="--")
            ax.set_aspect("equal")
            ax.set_xlim(-3.5, 3.5)
        fig.suptitle(f"paths of particles that stay in the trap region ({args.run_dir.rstrip('/').split('/')[-1]})",
                     fontsize=9)
        fig.tight_layout()
        fig.savefig(args.png, dpi=130)
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
