#!/usr/bin/env bash
# Installs the Debian 12 packages porebench needs that are not yet installed (run as root).
set -euo pipefail
packages=(cmake ninja-build g++ git libeigen3-dev libcgal-dev libsuitesparse-dev libhdf5-dev libgtest-dev
          libbenchmark-dev libtoml11-dev libcli11-dev libfmt-dev nlohmann-json3-dev python3 python3-matplotlib python3-h5py
          python3-numpy python3-markdown clang-format
          # Open MPI: the LBM slab decomposition and its ctest LbmMpi.TwoRanksEqualOneRank (mpirun -np 2);
          # optional, the build works without it (CMake option POREBENCH_MPI, lbm/Decomposition.hpp)
          libopenmpi-dev openmpi-bin
          chromium # headless, for the report's browser test (tests/harness/browser_test.py): 63 s to install
          # OpenBLAS, serial build: becomes libblas.so.3/liblapack.so.3 through Debian's alternatives.
          # Supernodal CHOLMOD (the pore-network pressure solve) is BLAS-bound; against the reference
          # netlib BLAS it cuts BM_PnmRebuildPeriodic/8000 from 3.55 to 1.09 s CPU (docs/pnm.md).
          # Serial, not pthread/openmp: no thread pool to oversubscribe the cores or fight OpenMP.
          libopenblas0-serial)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: missing packages and not root; run as root or: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
