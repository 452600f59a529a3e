#!/usr/bin/env bash
# calibrate-inertial-factor.sh: fits the pore network's inertial factor C_I (PnmOptions::
# inertialFactor on the paper_eq5 loss) on a calibration set that is not the bed suite's bed
# (issue 11, item 2; harness/suites/BedCalibrated.hpp uses the result): three random periodic
# packings of 500 spheres (radii +-20 %, eps 0.40 / 0.45 / 0.50, seeds 13 / 11 / 12) against
# Beetstra, van der Hoef & Kuipers 2007 at Re_p 100 and 300, in air (mu 1.8e-5 Pa s, rho 1.2).
# At a fixed superficial velocity dP = a U + C_I b U^2, so per run C_I = (F_BVK - F_0) / (F_1 - F_0)
# with F_0 the normalised drag without and F_1 with the inertial term (C_I = 1); C_I = their mean.
# Also prints F_0 / F_BVK at Re_p 1 (the viscous law alone). Each law runs at its default shape factor
# C_s (dempnm/Conductance.hpp: the fit against the LBM); the C_I it gives holds at that C_s only.
#   tools/calibrate-inertial-factor.sh [BUILD_DIR=build/release] [OUT_DIR=calibrate-inertial]
set -euo pipefail
build=${1:-build/release}
out=${2:-calibrate-inertial}
mkdir -p "$out"
packings=""
for spec in "0.40 13" "0.45 11" "0.50 12"; do
  set -- $spec
  name="random500_eps$1_seed$2"
  line=$("$build/bench/porebench_packing" random 500 "$1" "$2" periodic "$out/$name.csv")
  box=$(echo "$line" | sed -E 's/.* box ([^ ]+) .*/\1/')
  packings="$packings $name:$box"
done
for pk in $packings; do
  name=${pk%%:*}
  box=${pk#*:}
  for law in thompson_fogler thompson_fogler_series; do
    for re in 1 100 300; do
      for inertial in false true; do
        "$build/harness/porebench" drag --packing "$out/$name.csv" --box "$box" --reynolds "$re" --fluid pnm \
          --viscosity 1.8e-5 --density 1.2 --set conductance=$law --set inertial=$inertial \
          --json "$out/${name}_${law}_${re}_${inertial}.json" > /dev/null
      done
    done
  done
done
python3 - "$out" $packings <<'PY'
import json, sys
out, packings = sys.argv[1], [p.split(":")[0] for p in sys.argv[2:]]
for law in ("thompson_fogler", "thompson_fogler_series"):
    fits = []
    for name in packings:
        get = lambda re, inertial: json.load(open("%s/%s_%s_%d_%s.json" % (out, name, law, re, inertial)))
        low = get(1, "false")
        row = ["%s: F_0/F_BVK at Re 1 %.3f" % (name, low["normalized_drag"] / low["beetstra_normalized_drag"])]
        for re in (100, 300):
            f0, f1 = get(re, "false"), get(re, "true")
            ci = (f1["beetstra_normalized_drag"] - f0["normalized_drag"]) / (f1["normalized_drag"] - f0["normalized_drag"])
            fits.append(ci)
            row.append("C_I(Re %d) %.3f" % (re, ci))
        print(law, "|", ", ".join(row))
    print(law, "| C_I = mean of %d = %.3f" % (len(fits), sum(fits) / len(fits)))
PY
