#!/usr/bin/env bash
# The sanitize stage (issue 14): the sanitize preset (AddressSanitizer + UndefinedBehaviorSanitizer,
# any report fails: -fno-sanitize-recover) builds the unit-test and fuzz-test executables only (not the
# benchmarks or the validation tests) and runs them (ctest labels unit and fuzz). Run by .ci/run
# (POREBENCH_CI_SANITIZE=0 skips it), or by hand. The build is kept light (CMakeLists.txt: -g1, -O1
# for the kernels, -O0 for the harness and its tests); its CPU time before and after is in
# docs/harness.md "Reliability". Prints the wall time of the build and of the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
stage() { echo "sanitize: $1: $(($(date +%s) - $2)) s" >&2; }
t1=$(date +%s)
cmake --preset sanitize
cmake --build --preset sanitize --target porebench dem_packing_tests dem_contact_tests dem_system_tests \
  pnm_test pnm_fluid_model_test pnm_boundary_drag_test pnm_flux_inlet_test pnm_laws_test pnm_merge_test pnm_speed_test pnm_yade_test pnm_ghost_layer_test \
  lbm_unit_tests lbm_inplace_tests lbm_mapping_incremental_tests reference_test umb_tetrahedron_test \
  metrics_test harness_tests harness_fuzz_tests
# A unit-test executable missing from the list above would be skipped silently (CMake registers it
# as <name>_NOT_BUILT without a label): fail instead.
if unbuilt=$(ctest --preset sanitize -N | grep -o '[a-z_]*_NOT_BUILT' | grep -v validation); then
  echo "sanitize: add these to the build list in tools/sanitize-tests.sh: $unbuilt" >&2
  exit 1
fi
stage "build" "$t1"
t2=$(date +%s)
ctest --preset sanitize -L 'unit|fuzz'
stage "unit + fuzz tests" "$t2"
