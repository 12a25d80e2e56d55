"""Per-period forces of a Schäfer & Turek 2D-2 run (or of a part of one, e.g. a restarted run
that is too short for the window of schaefer_turek_2d2.py): for every lift period of the whole
forces.csv, between upward zero crossings of C_L − (max + min)/2, max C_L and max C_D (the
parabola-refined peaks of schaefer_turek_2d2.py), min C_L (the smallest sample), half the
peak-to-peak lift and St = D/(period Ū). Coefficients as in schaefer_turek_2d2.py.
--from T leaves out the rows before T (s): the start of a run from rest, whose force spikes
would otherwise set (max + min)/2 (an impulsive start in OpenFOAM: openfoam_cylinder.sh).

Usage: /usr/bin/python3 schaefer_turek_periods.py FORCES_CSV [--from T]
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from schaefer_turek_2d2 import D, RHO, U_MEAN, peak  # noqa: E402


def upward_crossings(t, cl):
    """Times where C_L crosses (max + min)/2 upwards, by linear interpolation between samples."""
    middle = 0.5 * (cl.max() + cl.min())
    return [t[i - 1] + (t[i] - t[i - 1]) * (middle - cl[i - 1]) / (cl[i] - cl[i - 1])
            for i in range(1, len(cl)) if cl[i - 1] < middle <= cl[i]]


def main():
    parser = argparse.ArgumentParser(description="Per-period forces of a 2D-2 run.")
    parser.add_argument("forces_csv", metavar="FORCES_CSV")
    parser.add_argument("--from", dest="start", type=float, default=None, metavar="T",
                        help="leave out the rows before T (s)")
    args = parser.parse_args()
    scale = 2.0 / (RHO * U_MEAN * U_MEAN * D)
    t, cd, cl = [], [], []
    with open(args.forces_csv) as f:
        for row in csv.DictReader(f):
            if row["boundary"] == "cylinder" and (args.start is None
                                                   or float(row["t"]) >= args.start):
                t.append(float(row["t"]))
                cd.append(scale * float(row["fx"]))
                cl.append(scale * float(row["fy"]))
    t, cd, cl = np.array(t), np.array(cd), np.array(cl)
    if len(t) < 3:
        sys.exit(f"{args.forces_csv}: fewer than 3 rows for the cylinder"
                 + ("" if args.start is None else f" from t = {args.start}"))
    crossings = upward_crossings(t, cl)
    for a, b in zip(crossings[:-1], crossings[1:]):
        inside = (t >= a) & (t < b)
        high, low = peak(t, cl, inside), cl[inside].min()
        print(f"period {a:.3f}-{b:.3f} s: max C_L {high:.4f}, min C_L {low:.4f}, "
              f"half peak-to-peak {(high - low) / 2:.4f}, max C_D {peak(t, cd, inside):.4f}, "
              f"St {D / ((b - a) * U_MEAN):.4f}")


if __name__ == "__main__":
    main()
