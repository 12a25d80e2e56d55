#!/usr/bin/python3
"""Checks of the steady T-junction flow (thesis §4.6) stored by `riley run` (type = "fluid").

Usage: /usr/bin/python3 bench/coupling/t_junction_flow_check.py FLOW.vtu [--branch 10]

Prints
  * the volume fluxes through the inlet (y = -branch) and the outlets (x = -branch, x = +branch),
    from the P1 velocity integrated exactly over the boundary triangles (the mean of the three
    nodal normal velocities times the area): mass conservation is outflow_left + outflow_right =
    inflow, each outlet 1/2 by the symmetry x -> -x;
  * per cross-section x = x0 of the right outlet branch (the left one by symmetry): the least
    axial velocity u_x in the core r < 0.35 L and near the wall, and the largest secondary
    (in-plane) speed |(u_y, u_z)|, from the nodes within half a slab of x0. Reversed axial flow
    (u_x < 0) in the core is the recirculation of the vortex breakdown in which Vigolo et al.
    (2014) and the thesis see the bubbles trapped; the secondary speed is the swirl of the
    vortex pair that the junction creates in each outlet.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from vtu_raw import read_vtu  # noqa: E402


def boundary_faces(cells):
    faces = np.concatenate([cells[:, [1, 2, 3]], cells[:, [0, 2, 3]], cells[:, [0, 1, 3]],
                            cells[:, [0, 1, 2]]])
    key = np.sort(faces, axis=1)
    _, inverse, counts = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    return faces[counts[inverse.ravel()] == 1]


def flux(points, velocity, faces, axis, value, tol=1e-6):
    on = np.all(np.abs(points[faces][:, :, axis] - value) < tol, axis=1)
    tri = faces[on]
    p = points[tri]
    area = 0.5 * np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1)
    return float(np.sum(area * velocity[tri][:, :, axis].mean(axis=1))), float(area.sum())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("vtu")
    ap.add_argument("--branch", type=float, default=10.0)
    args = ap.parse_args()
    f = read_vtu(args.vtu)
    x, u, cells = f["points"], f["velocity"], f["cells"]
    faces = boundary_faces(cells)
    b = args.branch
    q_in, a_in = flux(x, u, faces, 1, -b)
    q_left, a_left = flux(x, u, faces, 0, -b)
    q_right, a_right = flux(x, u, faces, 0, b)
    q_left = -q_left  # outward normal is -x at x = -b
    print(f"nodes {len(x)}, tetrahedra {len(cells)}")
    print(f"inflow  Q_in    = {q_in:.6f} (inlet area {a_in:.6f}, pi/4 = {np.pi / 4:.6f})")
    print(f"outflow Q_left  = {q_left:.6f}  Q_right = {q_right:.6f}")
    print(f"(Q_left + Q_right - Q_in)/Q_in = {(q_left + q_right - q_in) / q_in:.3e}, "
          f"Q_left/Q_in = {q_left / q_in:.5f}, Q_right/Q_in = {q_right / q_in:.5f}")
    print("right branch cross-sections (nodes within 0.1 L of x0; r = distance from the axis):")
    print("   x0   min u_x(r<0.35)  min u_x(r>=0.35)  max |u_yz|  max u_x")
    r = np.hypot(x[:, 1], x[:, 2])
    for x0 in [0.0, 0.5, 0.75, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 7.0, 9.0]:
        s = (np.abs(x[:, 0] - x0) < 0.1) & (x[:, 1] > -0.5)
        core, rim = s & (r < 0.35), s & (r >= 0.35)
        swirl = np.hypot(u[s, 1], u[s, 2])
        print(f"{x0:5.2f}  {u[core, 0].min():14.4f}  {u[rim, 0].min():16.4f}  "
              f"{swirl.max():10.4f}  {u[s, 0].max():7.4f}")


if __name__ == "__main__":
    main()
