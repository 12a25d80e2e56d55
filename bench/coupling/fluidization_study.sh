#!/usr/bin/env bash
# Minimum fluidization (examples/ergun/fluidization.toml): the settled bed of the example, free,
# under a superficial velocity ramped through U_mf. From bed.csv:
#   plateau   the mean pressure drop of the rows after the bed has lifted (Δp within 5 % of its
#             last value and U above the crossing), against the buoyant weight per area
#             (ρ_p − ρ_f) g Σ V_p / A = 346.7 Pa;
#   U_mf      where the fixed-bed branch, Δp = a U + b U² fitted to the rows below 70 % of the
#             weight, reaches the weight: against Wen & Yu (1966), Re_mf = √(33.7² + 0.0408 Ar)
#             − 33.7, and against Ergun's equation at the bed's porosity.
# Usage: bench/coupling/fluidization_study.sh [RILEY] [ELEMENT_SIZE] [RAMP]
#   (defaults: h = 0.004 m, ramp 0.03 m/s per s over 1.5 s; ~40 min on one core)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
riley="${1:-$root/build/bin/riley}"
h="${2:-0.004}"
ramp="${3:-0.03}"
example="$root/examples/ergun"
[[ -f "$example/packing.csv" ]] || "$example/prepare.sh" "$riley"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$example/mesh.sh" -setnumber h "$h" -o "$work/column.msh" > /dev/null
end=$(python3 -c "print(round(0.045 / $ramp / 0.01) * 0.01)")
"$riley" run "$example/fluidization.toml" -o "$work/run" --quiet \
  --set "mesh.file=\"$work/column.msh\"" --set "particles.release[0].file=\"$example/packing.csv\"" \
  --set "fluid.boundaries.inlet.value={z = \"$ramp * t\"}" --set "time.end=$end"
python3 - "$work/run/bed.csv" <<'PY'
import csv, math, sys
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(sys.argv[1]))]
mu, rho, rho_p, g, d, a, A, N = 1e-3, 1000.0, 2500.0, 9.81, 2e-3, 1e-3, 0.04**2, 9000
weight = (rho_p - rho) * g * N * 4 / 3 * math.pi * a**3 / A
fixed = [r for r in rows[1:] if r["pressure_drop"] < 0.7 * weight]
# Least squares Δp = a U + b U².
s11 = sum(r["superficial_velocity"]**2 for r in fixed); s12 = sum(r["superficial_velocity"]**3 for r in fixed)
s22 = sum(r["superficial_velocity"]**4 for r in fixed)
b1 = sum(r["superficial_velocity"] * r["pressure_drop"] for r in fixed)
b2 = sum(r["superficial_velocity"]**2 * r["pressure_drop"] for r in fixed)
det = s11 * s22 - s12 * s12
ca, cb = (b1 * s22 - b2 * s12) / det, (s11 * b2 - s12 * b1) / det
u_mf = (-ca + math.sqrt(ca * ca + 4 * cb * weight)) / (2 * cb)
last = rows[-1]["pressure_drop"]
plateau = [r for r in rows if r["superficial_velocity"] > 1.15 * u_mf and abs(r["pressure_drop"] / last - 1) < 0.05]
mean = sum(r["pressure_drop"] for r in plateau) / max(len(plateau), 1)
ar = d**3 * rho * (rho_p - rho) * g / mu**2
u_wen_yu = (math.sqrt(33.7**2 + 0.0408 * ar) - 33.7) * mu / (rho * d)
e, H = rows[0]["porosity"], rows[0]["bed_height"]
A2, B2 = H * 150 * mu * (1 - e)**2 / (e**3 * d * d), H * 1.75 * rho * (1 - e) / (e**3 * d)
u_ergun = (-A2 + math.sqrt(A2 * A2 + 4 * B2 * weight)) / (2 * B2)
print(f"buoyant weight per area {weight:.2f} Pa; bed porosity {e:.4f}, height {H:.4f} m")
print(f"fixed-bed branch: {len(fixed)} rows, Δp = {ca:.5g} U + {cb:.5g} U²; Ergun at ε: {A2:.5g} U + {B2:.5g} U²")
print(f"plateau: {len(plateau)} rows, mean {mean:.2f} Pa = {mean / weight:.4f} × the weight (last {last:.2f} Pa, U = {rows[-1]['superficial_velocity']:.4f} m/s, H = {rows[-1]['bed_height']:.4f} m)")
print(f"U_mf = {u_mf:.5f} m/s; Wen–Yu {u_wen_yu:.5f} m/s ({u_mf / u_wen_yu - 1:+.3f}); Ergun at the bed's porosity {u_ergun:.5f} m/s ({u_mf / u_ergun - 1:+.3f})")
PY
