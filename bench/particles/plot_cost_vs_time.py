#!/usr/bin/python3
"""Cost of the history force against simulated time (thesis Fig. 3.24).

Reads the CSV of bench_mre_cost_vs_time (method,particles,t,wall_per_simulated_second,
history_bytes_per_particle; several files may be given) and plots, for each method, the wall time
per simulated second against simulated time (log scale), with the history memory per particle on a
second panel. Prints per method: the median and spread after the first simulated second (t >= 2 s; the first includes start-up) and, for
"full", a least-squares line c0 + c1 t through its points and its value at --extrapolate-to
(the full method's cost grows linearly: every step sums over all past steps).

Usage: plot_cost_vs_time.py OUT.png IN.csv [IN.csv ...] [--extrapolate-to 100]
"""
import argparse
import csv
import collections

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(paths):
    series = collections.defaultdict(lambda: {"t": [], "wall": [], "bytes": []})
    for path in paths:
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                s = series[row["method"]]
                s["t"].append(float(row["t"]))
                s["wall"].append(float(row["wall_per_simulated_second"]))
                s["bytes"].append(float(row["history_bytes_per_particle"]))
    return {k: {q: np.array(v) for q, v in s.items()} for k, s in series.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("png")
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--extrapolate-to", type=float, default=100.0)
    args = parser.parse_args()
    series = read(args.csv)

    fig, (cost_ax, mem_ax) = plt.subplots(1, 2, figsize=(11, 4.2))
    for method, s in sorted(series.items()):
        cost_ax.semilogy(s["t"], s["wall"], "o-", ms=3, label=method)
        mem_ax.plot(s["t"], s["bytes"] / 1024.0, "o-", ms=3, label=method)
        steady = s["wall"][s["t"] >= 2.0]
        if method == "full":
            c1, c0 = np.polyfit(s["t"], s["wall"], 1)
            end = args.extrapolate_to
            print(f"full: wall per simulated s = {c0:.3g} + {c1:.3g} t (fit over "
                  f"t <= {s['t'].max():.0f} s); at t = {end:.0f} s: {c0 + c1 * end:.3g} s")
        elif steady.size:
            median = np.median(steady)
            within = np.mean(np.abs(steady / median - 1.0) <= 0.10)
            first, last = np.median(steady[: steady.size // 4]), np.median(steady[-steady.size // 4:])
            print(f"{method}: median {median:.3g} s per simulated s (min {steady.min():.3g}, "
                  f"max {steady.max():.3g}); {100 * within:.0f} % of the seconds within ±10 % of "
                  f"the median; median of the last quarter / first quarter = {last / first:.3f}")
    if "full" in series and "window_tail" in series:
        c1, c0 = np.polyfit(series["full"]["t"], series["full"]["wall"], 1)
        wt = np.median(series["window_tail"]["wall"][series["window_tail"]["t"] >= 2.0])
        end = args.extrapolate_to
        print(f"full / window_tail at t = {end:.0f} s (full extrapolated): "
              f"{(c0 + c1 * end) / wt:.0f}")
    cost_ax.set_xlabel("simulated time t (s)")
    cost_ax.set_ylabel("wall time per simulated second (s)")
    cost_ax.set_title("Cost per simulated second (thesis Fig. 3.24)")
    cost_ax.grid(True, which="both", alpha=0.3)
    cost_ax.legend()
    mem_ax.set_xlabel("simulated time t (s)")
    mem_ax.set_ylabel("history state per particle (KiB)")
    mem_ax.set_title("History memory per particle")
    mem_ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(args.png, dpi=120)


if __name__ == "__main__":
    main()
