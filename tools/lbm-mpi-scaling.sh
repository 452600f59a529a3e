#!/usr/bin/env bash
# lbm-mpi-scaling.sh: the LBM slab decomposition (lbm/Decomposition.hpp, issue 13) against OpenMP on
# the same fixed-bed permeability run, in one session, alternated ROUNDS times:
#   1x1: one rank, one thread;  1x2: one rank, two OpenMP threads;  2x1: mpirun -np 2, one thread each.
#   tools/lbm-mpi-scaling.sh [BUILD_DIR=build/release] [ROUNDS=3] [RESOLUTION=16] [OUT_DIR=lbm-mpi-scaling]
# The packing: 60 spheres, porosity 0.45, periodic (bench/packing: porebench_packing random 60 0.45 1),
# flow along z (the split axis); exactly 2 x check_interval = 400 steps (tolerance 0.999 stops at the
# second check). Prints per run: wall per step (the JSON's wall_s / steps), the process CPU
# (user + sys of all ranks, /usr/bin/time), the components of rank 0, and k; then the ratios
# 2x1 / 1x2 and the strong-scaling efficiency 1x1 / (2 x 2x1) per round. Needs mpirun (Open MPI).
set -euo pipefail
build=${1:-build/release}
rounds=${2:-3}
res=${3:-16}
out=${4:-lbm-mpi-scaling}
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
line=$("$build/bench/porebench_packing" random 60 0.45 1 periodic "$out/p60.csv")
box=$(echo "$line" | sed -E 's/.* box ([^ ]+) .*/\1/')
args=(permeability --packing "$out/p60.csv" --box "$box" --periodic x,y,z --axis z --fluid lbm
      --resolution "$res" --set tolerance=0.999 --set check_interval=200)
run() { # name, command...
  local name=$1
  shift
  /usr/bin/time -f '%e %U %S' -o "$out/$name.time" "$@" > "$out/$name.log" 2>&1
  python3 - "$out/$name" <<'PY'
import json, sys
base = sys.argv[1]
j = json.load(open(base + ".json"))
wall, user, sys_ = (float(v) for v in open(base + ".time").read().split()[-3:])
steps = j["diagnostics"]["steps"]
comp = " ".join(f"{k}={v / steps * 1e3:.2f}" for k, v in j["component_wall_s"].items())
print(f"{base.split('/')[-1]:>10}  wall/step {j['wall_s'] / steps * 1e3:8.2f} ms  cpu {user + sys_:7.2f} s  "
      f"[{comp}] ms/step  k {j['permeability_m2']:.15e}")
PY
}
for r in $(seq 1 "$rounds"); do
  OMP_NUM_THREADS=1 run "1x1_$r" "$build/harness/porebench" "${args[@]}" --threads 1 --json "$out/1x1_$r.json"
  OMP_NUM_THREADS=2 run "1x2_$r" "$build/harness/porebench" "${args[@]}" --threads 2 --json "$out/1x2_$r.json"
  OMP_NUM_THREADS=1 run "2x1_$r" mpirun --oversubscribe -np 2 -x OMP_NUM_THREADS "$build/harness/porebench" \
    "${args[@]}" --threads 1 --json "$out/2x1_$r.json"
done
python3 - "$out" "$rounds" <<'PY'
import json, sys
out, rounds = sys.argv[1], int(sys.argv[2])
w = lambda n: (lambda j: j["wall_s"] / j["diagnostics"]["steps"])(json.load(open(f"{out}/{n}.json")))
for r in range(1, rounds + 1):
    a, b, c = w(f"1x1_{r}"), w(f"1x2_{r}"), w(f"2x1_{r}")
    print(f"round {r}: 2x1 / 1x2 = {c / b:.3f}   strong-scaling efficiency 1x1 / (2 * 2x1) = {a / (2 * c):.3f}"
          f"   (OpenMP: 1x1 / (2 * 1x2) = {a / (2 * b):.3f})")
PY
