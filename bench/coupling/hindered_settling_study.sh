#!/usr/bin/env bash
# Hindered settling against Richardson–Zaki (examples/hindered_settling): the suspension of the
# example at six solid fractions (lattices n × n × ⌊0.8 n⌋ of spheres 2 cm / n apart, n = 9, 11,
# 13, 15, 16, 17: α_p = n³ (4πa³/3) / L³ = 0.048 … 0.322), each run 0.3 s; the settling
# velocity is the mean vz of the particles in the middle of the suspension (a quarter of its
# height from its top and bottom, 4 mm from the side walls), against
#   Di Felice's law solved for the run's α_f:  3πμd (v/α_f) f(α_f, Re_d) = α_f (ρ_p − ρ_f) V g,
#   Richardson & Zaki:                         v = v_t α_f^4.8 (v_t: Stokes).
# From n = 16 on, the particle step is halved (particles.substeps = 250): Di Felice's drag at
# α_f = 0.73 is 2.3 times a lone particle's, and the example's step (τ_p/2) exceeds its
# response time — the run refuses it (docs/verification/coupling.md).
# Usage: bench/coupling/hindered_settling_study.sh [RILEY] (about 40 s).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
riley="${1:-$root/build/bin/riley}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$root/examples/hindered_settling/mesh.sh" -o "$work/cube.msh" > /dev/null
for n in 9 11 13 15 16 17; do
  m=$(( n * 8 / 10 ))
  top=$(/usr/bin/python3 -c "print(0.02 * $m / $n)")
  sed -e "s|file = \"cube.msh\"|file = \"$work/cube.msh\"|" \
      -e "s|lattice = { .* }|lattice = { min = [0.0, 0.0, 0.0], max = [0.02, 0.02, $top], counts = [$n, $n, $m] }|" \
      "$root/examples/hindered_settling/case.toml" > "$work/case_$n.toml"
  substeps=125
  (( n >= 16 )) && substeps=250
  "$riley" run "$work/case_$n.toml" -o "$work/run_$n" --quiet --set particles.substeps=$substeps
done
/usr/bin/python3 - "$work" <<'PY'
import csv, math, sys, statistics
work = sys.argv[1]
a, rho_f, nu, rho_p, g, L = 5e-4, 1000.0, 1e-3, 2500.0, 9.81, 0.02
d, mu, V = 2 * a, rho_f * nu, 4 / 3 * math.pi * a**3
v_t = 2 * a * a * (rho_p - rho_f) * g / (9 * mu)
def f_di_felice(alpha, re_d):  # src/particles/forces/dense_drag/di_felice.hpp
    re_s = alpha * re_d
    chi = 3.7 - 0.65 * math.exp(-0.5 * (1.5 - math.log10(re_s)) ** 2) if re_s > 0 else 3.7
    return (0.63 * math.sqrt(re_s) + 4.8) ** 2 / 24 * alpha ** (1 - chi)
def v_di_felice(alpha):
    lo, hi = 0.0, 1.0
    for _ in range(200):
        v = (lo + hi) / 2
        drag = 3 * math.pi * mu * d * (v / alpha) * f_di_felice(alpha, d * v / alpha / nu)
        lo, hi = (lo, v) if drag > alpha * (rho_p - rho_f) * V * g else (v, hi)
    return lo
print(f"v_t = {v_t:.5e} m/s")
print("alpha_p | particles | middle | v_p (m/s) | Di Felice | v_p/DF − 1 | RZ n=4.8 | v_p/RZ − 1 | n measured")
for n in (9, 11, 13, 15, 16, 17):
    rows = list(csv.DictReader(open(f"{work}/run_{n}/particles.csv")))
    z = [float(r["z"]) for r in rows]
    lo, hi = min(z), max(z)
    mid = [r for r in rows if r["status"] == "inside" and lo + 0.25 * (hi - lo) < float(r["z"]) < hi - 0.25 * (hi - lo)
           and all(0.004 < float(r[c]) < 0.016 for c in "xy")]
    v = -statistics.mean(float(r["vz"]) for r in mid)
    alpha = 1 - n**3 * V / L**3
    df, rz = v_di_felice(alpha), v_t * alpha**4.8
    print(f"{1 - alpha:.3f} | {len(rows)} | {len(mid)} | {v:.4e} | {df:.4e} | {v / df - 1:+.3f} | {rz:.4e} | {v / rz - 1:+.3f} | {math.log(v / v_t) / math.log(alpha):.2f}")
PY
