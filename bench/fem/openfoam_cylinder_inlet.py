"""Writes the parabolic inflow of the Schäfer & Turek channel for OpenFOAM: reads the inlet face
centres from CASE/0/C (written by `postProcess -func writeCellCentres`) and writes
CASE/0/inlet_profile, the value entry of the inlet's fixedValue condition:
u = (4 Um y (H - y) / H², 0, 0), Um = 1.5 m/s, H = 0.41 m (Schäfer & Turek 1996).

Usage: /usr/bin/python3 openfoam_cylinder_inlet.py CASE
"""
import os
import re
import sys

UM, H = 1.5, 0.41


def inlet_centres(path):
    """The face centres of the inlet patch of the cell-centre field at `path`."""
    text = open(path).read()
    match = re.search(r"\binlet\s*\{[^}]*?nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;",
                      text, re.S)
    if not match:
        sys.exit(f"{path}: no nonuniform List<vector> for the patch 'inlet'")
    count = int(match.group(1))
    centres = [tuple(float(v) for v in triple.split())
               for triple in re.findall(r"\(([^()]*)\)", match.group(2))]
    if len(centres) != count:
        sys.exit(f"{path}: the inlet list says {count} faces but holds {len(centres)}")
    return centres


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: openfoam_cylinder_inlet.py CASE")
    case = sys.argv[1]
    centres = inlet_centres(os.path.join(case, "0", "C"))
    lines = [f"nonuniform List<vector> {len(centres)}", "("]
    for _, y, _ in centres:
        lines.append(f"({4.0 * UM * y * (H - y) / H**2:.12g} 0 0)")
    lines.append(")")
    with open(os.path.join(case, "0", "inlet_profile"), "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
