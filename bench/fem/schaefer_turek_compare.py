"""Overlays the last lift period of several Schäfer & Turek 2D-2 runs (Riley's or OpenFOAM's
forces.csv, see openfoam_cylinder.sh): C_L and C_D against the phase of the period, from the
last upward crossing of C_L through (max + min)/2 but one to the last, with the reference
intervals of max C_L and max C_D (Schäfer & Turek 1996) and each run's (max + min)/2 lift
offset (maxima refined by a parabola, as in schaefer_turek_periods.py); the middle panel
enlarges the lift maximum.

Usage: /usr/bin/python3 schaefer_turek_compare.py OUT_PNG LABEL=FORCES_CSV[@T_FROM] ...
  T_FROM (s): rows before it are left out (a run from rest starts with force spikes)
"""
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from schaefer_turek_2d2 import D, REFERENCE, RHO, U_MEAN, peak  # noqa: E402
from schaefer_turek_periods import upward_crossings  # noqa: E402


def last_period(path, start):
    """Phase in [0, 1], C_L and C_D over the last complete lift period of the run at `path`."""
    scale = 2.0 / (RHO * U_MEAN * U_MEAN * D)
    t, cd, cl = [], [], []
    with open(path) as f:
        for row in csv.DictReader(f):
            if row["boundary"] == "cylinder" and float(row["t"]) >= start:
                t.append(float(row["t"]))
                cd.append(scale * float(row["fx"]))
                cl.append(scale * float(row["fy"]))
    t, cd, cl = np.array(t), np.array(cd), np.array(cl)
    up = upward_crossings(t, cl)
    if len(up) < 2:
        sys.exit(f"{path}: no complete lift period after t = {start}")
    inside = (t >= up[-2]) & (t <= up[-1])
    return (t[inside] - up[-2]) / (up[-1] - up[-2]), cl[inside], cd[inside]


def main():
    if len(sys.argv) < 3:
        sys.exit("usage: schaefer_turek_compare.py OUT_PNG LABEL=FORCES_CSV[@T_FROM] ...")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (lift, zoom, drag) = plt.subplots(1, 3, figsize=(16, 4.8))
    for item in sys.argv[2:]:
        label, _, source = item.partition("=")
        path, _, start = source.partition("@")
        phase, cl, cd = last_period(path, float(start) if start else 0.0)
        every = np.ones(len(phase), dtype=bool)
        high = peak(phase, cl, every)  # as schaefer_turek_periods.py: parabola-refined maximum
        offset = 0.5 * (high + cl.min())
        line, = lift.plot(phase, cl, lw=1.2,
                          label=f"{label}: max {high:.4f}, (max+min)/2 {offset:+.4f}")
        lift.axhline(offset, color=line.get_color(), lw=0.6, ls=":")
        zoom.plot(phase, cl, lw=1.2, color=line.get_color())
        drag.plot(phase, cd, lw=1.2, color=line.get_color(),
                  label=f"{label}: max {peak(phase, cd, every):.4f}")
    lift.axhspan(*REFERENCE["max_cl"], color="green", alpha=0.25, label="max C_L interval")
    zoom.axhspan(*REFERENCE["max_cl"], color="green", alpha=0.25)
    zoom.set(xlim=(0.15, 0.35), ylim=(0.95, 1.07), xlabel="phase in the last lift period",
             ylabel="C_L", title="lift near its maximum")
    drag.axhspan(*REFERENCE["max_cd"], color="green", alpha=0.25, label="max C_D interval")
    lift.set(xlabel="phase in the last lift period", ylabel="C_L", title="lift")
    drag.set(xlabel="phase in the last lift period", ylabel="C_D", title="drag")
    lift.legend(fontsize=7, loc="lower left")
    drag.legend(fontsize=7, loc="lower left")
    fig.suptitle("Schäfer & Turek 2D-2: Riley (P1/P1 ASGS) and OpenFOAM pimpleFoam (FV)")
    fig.tight_layout()
    temporary = sys.argv[1] + ".tmp.png"
    fig.savefig(temporary, dpi=110)
    os.replace(temporary, sys.argv[1])


if __name__ == "__main__":
    main()
