#!/usr/bin/env python3
"""Speed of two builds side by side, interleaved (old, new, old, new, ...) on one machine, so that
a drift of the machine's speed hits both alike: the Google Benchmark programs bench_mre and
bench_dem_settling, and the frozen-flow throughput of `riley run`
(bench/coupling/frozen_flow_throughput.sh).

    bench/compare_builds.py OLD_BIN_DIR NEW_BIN_DIR [--rounds 5] [--frozen "CELLS SPACING STEPS"]

OLD_BIN_DIR and NEW_BIN_DIR hold riley, bench_mre and bench_dem_settling (e.g. a copy of an
earlier build's bin/ and build/bin). Prints, per benchmark, the best and the median time of each build over
the rounds (a rate is shown as it is measured, its ratio as the ratio of times) and the ratios
new/old of both (< 1: the new build is faster); the load average before each round on stderr.
"""
import argparse, json, os, re, statistics, subprocess, sys

def google_benchmark(program):
    out = subprocess.run([program, "--benchmark_format=json"], check=True, capture_output=True,
                         text=True).stdout
    return {b["name"]: b["real_time"] * {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
            for b in json.loads(out)["benchmarks"]}

def frozen_flow(riley, args):
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "coupling",
                          "frozen_flow_throughput.sh")
    out = subprocess.run([script, riley] + args.split(), check=True, capture_output=True,
                         text=True).stdout
    rate = re.search(r"([0-9.e+]+) particle-steps/s", out)
    return {"frozen_flow particle-steps/s": float(rate.group(1))}

def main():
    p = argparse.ArgumentParser()
    p.add_argument("old"); p.add_argument("new")
    p.add_argument("--rounds", type=int, default=5)
    p.add_argument("--frozen", default="55 0.00316 200",
                   help="CELLS SPACING STEPS of frozen_flow_throughput.sh ('' to skip)")
    a = p.parse_args()
    results = {"old": {}, "new": {}}
    for r in range(a.rounds):
        print(f"round {r + 1}/{a.rounds}, load {os.getloadavg()[0]:.2f}", file=sys.stderr, flush=True)
        for build in ("old", "new"):
            d = getattr(a, build)
            measured = {}
            measured.update(google_benchmark(os.path.join(d, "bench_mre")))
            measured.update(google_benchmark(os.path.join(d, "bench_dem_settling")))
            if a.frozen:
                measured.update(frozen_flow(os.path.join(d, "riley"), a.frozen))
            for name, value in measured.items():
                results[build].setdefault(name, []).append(value)
    # The best of the rounds (the least disturbed) and the median; rates are inverted to times.
    print(f"| benchmark | old best / median of {a.rounds} | new best / median | new/old best | "
          "new/old median |")
    print("|---|---|---|---|---|")
    for name in results["old"]:
        rate = "particle-steps" in name
        old, new = results["old"][name], results["new"][name]
        best = (max if rate else min)
        unit = "" if rate else " s"
        ratio_best = (best(old) / best(new)) if rate else (best(new) / best(old))
        ratio_median = (statistics.median(old) / statistics.median(new) if rate
                        else statistics.median(new) / statistics.median(old))
        shown = name.replace("/iterations:20/real_time", "").replace("/iterations:200/real_time", "")
        print(f"| {shown}{' (time per particle-step)' if rate else ''} | {best(old):.4g}{unit} / "
              f"{statistics.median(old):.4g}{unit} | {best(new):.4g}{unit} / "
              f"{statistics.median(new):.4g}{unit} | {ratio_best:.3f} | {ratio_median:.3f} |")

if __name__ == "__main__":
    main()
