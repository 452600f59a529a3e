# Harness unit tests (LABELS unit): scene errors, CLI exit codes, output contracts, reports.
add_executable(harness_tests SceneReaderTest.cpp)
target_link_libraries(harness_tests PRIVATE porebench_harness porebench_options GTest::gtest_main)
gtest_discover_tests(harness_tests PROPERTIES LABELS unit)
