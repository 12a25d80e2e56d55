#!/usr/bin/env python3
"""Random loose positions of N equal spheres in a square column (random sequential addition:
each new centre drawn uniformly in the box and kept if it overlaps no earlier sphere), written
as a CSV with columns x,y,z (m) for [[particles.release]] file = "initial.csv" of settle.toml.

    python3 initial_positions.py                       # 9000 spheres, a = 1 mm, 40 mm column
    python3 initial_positions.py --count 300 --width 0.012 --height 0.03 -o small.csv

The spheres then settle under gravity into a random packing (settle.toml, a dem run)."""
import argparse
import math
import random


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--count", type=int, default=9000, help="number of spheres")
    p.add_argument("--radius", type=float, default=0.001, help="sphere radius a (m)")
    p.add_argument("--width", type=float, default=0.04, help="column width W (m)")
    p.add_argument("--bottom", type=float, default=0.0, help="lowest centre above a (m)")
    p.add_argument("--height", type=float, default=0.1,
                   help="height of the box the centres are drawn in (m)")
    p.add_argument("--gap", type=float, default=0.05,
                   help="least gap between spheres, in radii (they start apart)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("-o", "--output", default="initial.csv")
    args = p.parse_args()
    a, w = args.radius, args.width
    lo = (a, a, args.bottom + a)
    hi = (w - a, w - a, args.bottom + args.height - a)
    least = (2 + args.gap) * a
    cell = least
    grid = {}
    rng = random.Random(args.seed)
    centres = []
    tries = 0
    while len(centres) < args.count:
        tries += 1
        if tries > 1000 * args.count:
            raise SystemExit(f"initial_positions: only {len(centres)} of {args.count} spheres "
                             f"fit: raise --height")
        c = tuple(rng.uniform(lo[k], hi[k]) for k in range(3))
        key = tuple(int(c[k] // cell) for k in range(3))
        clear = True
        for i in (-1, 0, 1):
            for j in (-1, 0, 1):
                for k in (-1, 0, 1):
                    for o in grid.get((key[0] + i, key[1] + j, key[2] + k), ()):
                        if math.dist(c, o) < least:
                            clear = False
                            break
                    if not clear:
                        break
                if not clear:
                    break
            if not clear:
                break
        if clear:
            grid.setdefault(key, []).append(c)
            centres.append(c)
    with open(args.output + ".tmp", "w") as f:
        f.write("x,y,z\n")
        for c in centres:
            f.write(f"{c[0]!r},{c[1]!r},{c[2]!r}\n")
    import os
    os.replace(args.output + ".tmp", args.output)
    fraction = len(centres) * 4 / 3 * math.pi * a ** 3 / (w * w * args.height)
    print(f"initial_positions: {len(centres)} spheres in {args.output} "
          f"(solid fraction {fraction:.3f} of the box)")


if __name__ == "__main__":
    main()
