#!/usr/bin/env bash
# Ergun's fixed bed (examples/ergun): the settled packing of the example (9000 beads, d = 2 mm,
# in a 40 mm column of water) at particle Reynolds numbers Re_p = U d/ν = 1, 5, 20, 100, 500,
# with each of the six dense drag laws; the last row of each run's bed.csv against Ergun (1952)
#   Δp = H [150 μ U (1 − ε)²/(ε³ d²) + 1.75 ρ U² (1 − ε)/(ε³ d)]
# at the bed's height H and porosity ε (bed.csv), and inside the bed: the pressure gradient
# between the mean pressures of two 4 × 4 grids of probes at z = 25 and 40 mm (2.5 R from the
# bed's faces) against Ergun's gradient at that slab's porosity (the exact volume of the spheres
# in it, from the packing) and U. The whole bed's ratio mixes the loose top layer and the dense
# middle (Ergun's law is convex in ε); the slab's is the law itself
# (docs/verification/coupling.md).
# Usage: bench/coupling/ergun_study.sh [RILEY] [ELEMENT_SIZE]   (default h = 0.004 m: 11k
# tetrahedra, ~20 s per run, 30 runs; the example's own mesh is 0.0025). RE and LAWS narrow
# the sweep, e.g. RE=20 LAWS=ergun_wen_yu for a mesh study (one run per element size).
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
riley="${1:-$root/build/bin/riley}"
h="${2:-0.004}"
example="$root/examples/ergun"
[[ -f "$example/packing.csv" ]] || "$example/prepare.sh" "$riley"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$example/mesh.sh" -setnumber h "$h" -o "$work/column.msh" > /dev/null
cp "$example/case.toml" "$work/case.toml"
for z in 0.025 0.04; do
  for x in 0.005 0.015 0.025 0.035; do
    for y in 0.005 0.015 0.025 0.035; do
      printf '[[output.probes]]\nname = "p_%s_%s_%s"\nposition = [%s, %s, %s]\n' "$x" "$y" "$z" "$x" "$y" "$z" >> "$work/case.toml"
    done
  done
done
laws="${LAWS:-ergun_wen_yu di_felice beetstra tenneti rong tang}"
res="${RE:-1 5 20 100 500}"
for re in $res; do
  u=$(python3 -c "print($re * 1e-6 / 2e-3)")
  # The step: 0.01 s up to Re_p = 20; then a Courant number U Δt / h ≈ 0.3 in the bed (the
  # Picard iterations diverge at Re_p = 500 with 0.01 s), 0.2 s of flow at least.
  step=$(python3 -c "print(min(0.01, 0.3 * $h * 0.41 / $u))")
  end=$(python3 -c "s = $step; print(max(20, round(0.2 / s)) * s)")
  for law in $laws; do
    "$riley" run "$work/case.toml" -o "$work/run_${re}_$law" --quiet \
      --set "mesh.file=\"$work/column.msh\"" --set "particles.release[0].file=\"$example/packing.csv\"" \
      --set "fluid.boundaries.inlet.value=[0, 0, $u]" --set "forces.drag=\"$law\"" \
      --set "time.step=$step" --set "time.end=$end" --set "output.forces_every=10" \
      || { echo "ergun_study: Re_p = $re, $law failed" >&2; touch "$work/run_${re}_$law.failed"; }
  done
done
python3 - "$work" "$laws" "$example/packing.csv" "$res" "$h" <<'PY'
import csv, math, os, sys
work, laws, packing = sys.argv[1], sys.argv[2].split(), sys.argv[3]
res, h = [int(r) for r in sys.argv[4].split()], float(sys.argv[5])
mu, rho, d, a, W = 1e-3, 1000.0, 2e-3, 1e-3, 0.04
z_low, z_high = 0.025, 0.04
# The slab's porosity: the spheres' exact volume between the two planes (spherical caps).
def below(c, z):  # volume of the sphere centred at height c below the plane z
    h = min(max(z - (c - a), 0.0), 2 * a)
    return math.pi * h * h * (3 * a - h) / 3
rows = list(csv.DictReader(open(packing)))
last = max(float(r["t"]) for r in rows)
centres = [float(r["z"]) for r in rows if float(r["t"]) == last]
solid = sum(below(c, z_high) - below(c, z_low) for c in centres)
eps_slab = 1 - solid / (W * W * (z_high - z_low))
def ergun(U, e):
    return 150 * mu * U * (1 - e)**2 / (e**3 * d * d) + 1.75 * rho * U * U * (1 - e) / (e**3 * d)
def slab_gradient(run):
    rows = list(csv.DictReader(open(f"{run}/probes.csv")))
    t = max(float(r["t"]) for r in rows)
    p = {}
    for r in rows:
        if float(r["t"]) == t:
            p.setdefault(float(r["z"]), []).append(float(r["p"]))
    return (sum(p[z_low]) / len(p[z_low]) - sum(p[z_high]) / len(p[z_high])) / (z_high - z_low)
print(f"h = {h} m; slab z = {z_low}–{z_high} m: porosity {eps_slab:.4f}")
print("| Re_p | U (m/s) | ε | H (m) | Ergun Δp (Pa) | " + " | ".join(f"{l} Δp/Ergun" for l in laws) + " | slab gradient / Ergun, ergun_wen_yu |")
print("|---" * (6 + len(laws)) + "|")
for re in res:
    cells, slab = [], None
    for law in laws:
        if os.path.exists(f"{work}/run_{re}_{law}.failed"):
            cells.append("failed")
            continue
        r = list(csv.DictReader(open(f"{work}/run_{re}_{law}/bed.csv")))[-1]
        U, dp, H, e = (float(r[k]) for k in ("superficial_velocity", "pressure_drop", "bed_height", "porosity"))
        erg = H * ergun(U, e)
        cells.append(f"{dp / erg:.4f}")
        if law == "ergun_wen_yu":
            slab = slab_gradient(f"{work}/run_{re}_{law}") / ergun(U, eps_slab)
            head = f"| {re} | {U:.4g} | {e:.4f} | {H:.4f} | {erg:.5g} |"
    print(head + " " + " | ".join(cells) + f" | {slab:.4f} |")
PY
