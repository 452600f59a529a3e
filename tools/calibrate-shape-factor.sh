#!/usr/bin/env bash
# calibrate-shape-factor.sh: fits the throat shape factor C_s of the pore network (PnmOptions::
# shapeFactor, in thompson_fogler and thompson_fogler_series alike) against the converged lattice
# Boltzmann permeability (issue 11, item 4), on a calibration set, and judges it on held-out packings.
# Packings: random periodic boxes of N spheres (radii +-20 %, bench/porebench_packing) at eps
# 0.38 / 0.43 / 0.48, seeds 1-4; seeds 1 and 2 calibrate, seeds 3 and 4 are held out. The
# generator leaves overlaps up to ~2 % of a radius in these small boxes: --overlap-tolerance 0.05
# (the same spheres go to both methods). Runs seed-major (1, 3, 2, 4), so a partial run covers
# every porosity in both sets; the fit uses the packings whose four results are all there.
# LBM: `porebench permeability --fluid lbm` (TRT, Bouzidi) at 16 and 24 cells/d, one thread,
# Richardson-extrapolated with order 2: k_inf = k24 + (k24 - k16) / ((24/16)^2 - 1); the
# convergence error stated is |k_inf - k24| / k_inf. PNM: default options but C_s = 1 (set: the
# default is the fit, dempnm/Conductance.cpp calibratedShapeFactor).
# Since k_pnm ~ 1 / C_s exactly (test PnmLaws.ShapeFactorDividesTheThompsonFoglerConductanceOnly),
# C_s = geometric mean over the calibration set of k_pnm(C_s = 1) / k_inf (the least-squares fit of
# log k). Writes OUT/rows.csv (one row per packing) and prints the fit and the held-out errors.
#   tools/calibrate-shape-factor.sh [BUILD_DIR=build/release] [OUT_DIR=calibrate-shape] [N=30]
# A result already in OUT_DIR is not recomputed (delete it to rerun); FIT_ONLY=1 runs nothing and
# fits what is there.
set -euo pipefail
build=${1:-build/release}
out=${2:-calibrate-shape}
n=${3:-30}
mkdir -p "$out"
export OMP_NUM_THREADS=1
names=""
for seed in 1 3 2 4; do
  for eps in 0.38 0.43 0.48; do
    name="random${n}_eps${eps}_seed${seed}"
    line=$("$build/bench/porebench_packing" random "$n" "$eps" "$seed" periodic "$out/$name.csv.new")
    mv "$out/$name.csv.new" "$out/$name.csv"
    box=$(echo "$line" | sed -E 's/.* box ([^ ]+) .*/\1/')
    run() {
      "$build/harness/porebench" permeability --packing "$out/$name.csv" --box "$box" --periodic x,y,z \
        --axis z --threads 1 --overlap-tolerance 0.05 "$@" > /dev/null
    }
    [ "${FIT_ONLY:-0}" = 1 ] && { names="$names $name:$eps:$seed"; continue; }
    for res in 16 24; do
      [ -f "$out/${name}_lbm$res.json" ] || run --fluid lbm --resolution "$res" --json "$out/${name}_lbm$res.json" ||
        echo "$name: LBM at $res cells/d failed" >&2
    done
    for law in thompson_fogler thompson_fogler_series; do
      [ -f "$out/${name}_$law.json" ] || run --fluid pnm --conductance "$law" --set shape_factor=1 --json "$out/${name}_$law.json" ||
        echo "$name: PNM $law failed" >&2
    done
    names="$names $name:$eps:$seed"
  done
done
python3 - "$out" $names <<'PY'
import json, math, os, sys
out = sys.argv[1]
done = lambda n: all(os.path.exists("%s/%s_%s.json" % (out, n, t)) for t in ("lbm16", "lbm24", "thompson_fogler", "thompson_fogler_series"))
rows = [r.split(":") for r in sys.argv[2:] if done(r.split(":")[0])]
k = lambda name, tag: json.load(open("%s/%s_%s.json" % (out, name, tag)))["k_over_d2"]
laws = ("thompson_fogler", "thompson_fogler_series")
table = []
with open("%s/rows.csv" % out, "w") as f:
    f.write("packing,eps,seed,set,lbm16,lbm24,lbm_inf,conv_err,%s\n" % ",".join(laws))
    for name, eps, seed in rows:
        k16, k24 = k(name, "lbm16"), k(name, "lbm24")
        kinf = k24 + (k24 - k16) / (1.5 ** 2 - 1)
        part = "calibration" if int(seed) <= 2 else "held_out"
        kp = [k(name, law) for law in laws]
        table.append((name, float(eps), part, k16, k24, kinf, kp))
        f.write("%s,%s,%s,%s,%.6g,%.6g,%.6g,%.4f,%s\n" % (name, eps, seed, part, k16, k24, kinf,
                abs(kinf - k24) / kinf, ",".join("%.6g" % v for v in kp)))
for name, eps, part, k16, k24, kinf, kp in table:
    print("%-28s %-11s LBM k/d^2 16: %.6f 24: %.6f inf: %.6f (conv %.1f %%) | TF/LBM %.3f series/LBM %.3f"
          % (name, part, k16, k24, kinf, 100 * abs(kinf - k24) / kinf, kp[0] / kinf, kp[1] / kinf))
for i, law in enumerate(laws):
    cal = [r[6][i] / r[5] for r in table if r[2] == "calibration"]
    cs = math.exp(sum(math.log(c) for c in cal) / len(cal))
    held = [(r[1], r[6][i] / r[5]) for r in table if r[2] == "held_out"]
    before = [abs(v - 1) for _, v in held]
    after = [abs(v / cs - 1) for _, v in held]
    print("%s | C_s = %.4f (calibration ratios %.3f-%.3f) | held-out |k/k_LBM - 1|: before mean %.1f %% max %.1f %%, "
          "after mean %.1f %% max %.1f %%" % (law, cs, min(cal), max(cal), 100 * sum(before) / len(before),
          100 * max(before), 100 * sum(after) / len(after), 100 * max(after)))
PY
