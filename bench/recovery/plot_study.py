#!/usr/bin/python3
"""Plots and tables of the recovery study (thesis Figs. 4.5-4.6) from the CSV files written by
recovery_study. Usage: plot_study.py DIR  (reads DIR/<field>_<family>.csv, writes
DIR/recovery_<field>.png and DIR/orders.md)."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

FAMILIES = ["irregular", "regular_conformal", "regular_nonconformal"]
METHODS = ["standard", "l2", "ppr", "ffc"]
STYLE = {"standard": ("tab:blue", "o"), "l2": ("tab:orange", "s"), "ppr": ("tab:green", "^"), "ffc": ("tab:red", "D")}
SCALE = {"sines": 2.0, "ethier": 4.0}  # the thesis normalizes h by pi/omega = 2 and pi/a = 4


def read(directory, field, family):
    path = os.path.join(directory, f"{field}_{family}.csv")
    if not os.path.exists(path):
        return {}
    rows = {}
    for r in csv.DictReader(open(path)):
        rows.setdefault(r["method"], []).append(r)
    return rows


def order(rows, key):
    if len(rows) < 2:
        return float("nan")
    a, b = rows[-2], rows[-1]
    return math.log(float(a[key]) / float(b[key])) / math.log(float(a["h"]) / float(b["h"]))


def levels(rows):
    """The two finest levels, from which the orders are taken."""
    return "→".join(r["n"] for r in rows[-2:])


def main(directory):
    table = ["| field | family | method | levels n | E2(u·∇u) finest | order u·∇u | E2(Δu) finest | order Δu | Emax(u·∇u) finest | ppr fallbacks |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for field in ["sines", "ethier"]:
        fig, axes = plt.subplots(3, 2, figsize=(10, 12), sharex=True)
        for row, family in enumerate(FAMILIES):
            data = read(directory, field, family)
            for col, (quantity, title) in enumerate([("convective", "u·∇u"), ("laplacian", "Δu")]):
                ax = axes[row][col]
                for method in METHODS:
                    rows = data.get(method, [])
                    if not rows:
                        continue
                    color, marker = STYLE[method]
                    h = [float(r["h"]) / SCALE[field] for r in rows]
                    e2 = [float(r[f"e2_{quantity}"]) for r in rows]
                    emax = [float(r[f"emax_{quantity}"]) for r in rows]
                    p = order(rows, f"e2_{quantity}")
                    ax.loglog(h, e2, marker=marker, color=color, label=f"{method} ({p:.2f})")
                    ax.loglog(h, emax, marker=marker, color=color, markerfacecolor="none", linestyle=":")
                ax.set_title(f"{family}: {title}")
                ax.grid(True, which="both", alpha=0.3)
                ax.legend(fontsize=8)
                if row == 2:
                    ax.set_xlabel(f"h / {SCALE[field]:g}")
                if col == 0:
                    ax.set_ylabel("E2 (full), Emax (hollow)")
            for method in METHODS:
                rows = data.get(method, [])
                if rows:
                    last = rows[-1]
                    table.append(
                        f"| {field} | {family} | {method} | {levels(rows)} | {float(last['e2_convective']):.3e} | {order(rows, 'e2_convective'):.2f} | "
                        f"{float(last['e2_laplacian']):.3e} | {order(rows, 'e2_laplacian'):.2f} | {float(last['emax_convective']):.3e} | "
                        f"{last['fallbacks'] if method == 'ppr' else '-'} |")
        fig.suptitle(f"Recovery errors, field '{field}' on [0,4]^3 (orders from the two finest meshes)")
        fig.tight_layout()
        fig.savefig(os.path.join(directory, f"recovery_{field}.png"), dpi=110)
        plt.close(fig)
    open(os.path.join(directory, "orders.md"), "w").write("\n".join(table) + "\n")
    print("\n".join(table))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
