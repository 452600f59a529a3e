# Harness unit tests (LABELS unit): scene errors and overrides, every case file under cases/ (and
# the [pnm] and [lbm] scenes of cases/fluid/ run and checked), the real `porebench` binary (exit codes, nothing
# written on bad input, output files), summary.json round-trip, atomic writes, self-contained reports.
add_executable(harness_tests SceneReaderTest.cpp SchemaTest.cpp SceneOverridesTest.cpp CaseFilesTest.cpp CliTest.cpp InputChecksTest.cpp FaultTest.cpp OutputTest.cpp ReportTest.cpp MetricsTest.cpp)
target_link_libraries(harness_tests PRIVATE porebench_harness porebench_options GTest::gtest_main)
target_compile_definitions(harness_tests PRIVATE POREBENCH_EXE="$<TARGET_FILE:porebench>")
add_dependencies(harness_tests porebench)
gtest_discover_tests(harness_tests PROPERTIES LABELS unit)

# The coupled periodic cell's stability hard case (LABELS validation: ~1 min on one core).
add_executable(harness_validation_tests PeriodicCellTest.cpp)
target_link_libraries(harness_validation_tests PRIVATE porebench_harness porebench_options GTest::gtest_main)
gtest_discover_tests(harness_validation_tests PROPERTIES LABELS validation)

# The bounded fuzz test (LABELS fuzz, fixed seed and corpus, well under a minute): mutated scenes
# through the reader, mutated packings and options through the permeability input path.
add_executable(harness_fuzz_tests FuzzTest.cpp)
target_link_libraries(harness_fuzz_tests PRIVATE porebench_harness porebench_options GTest::gtest_main)
gtest_discover_tests(harness_fuzz_tests PROPERTIES LABELS fuzz)
