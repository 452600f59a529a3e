# Reference closed forms and tables (reference/) against hand-derived values, and the deviation
# metrics (harness/Metrics) against closed forms. Both are fast unit tests (well under a second).
add_executable(reference_test reference_test.cpp)
target_include_directories(reference_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(reference_test PRIVATE GTest::gtest_main porebench_options)
gtest_discover_tests(reference_test PROPERTIES LABELS unit)

# Metrics.cpp is compiled in directly so this test does not depend on how the harness library is
# assembled.
add_executable(metrics_test metrics_test.cpp ${PROJECT_SOURCE_DIR}/harness/Metrics.cpp)
target_include_directories(metrics_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(metrics_test PRIVATE GTest::gtest_main porebench_options)
gtest_discover_tests(metrics_test PROPERTIES LABELS unit)

# The regular tetrahedron behind the paper's Eqs. 12-14 (issue 17), closed forms.
add_executable(umb_tetrahedron_test umb_tetrahedron_test.cpp)
target_include_directories(umb_tetrahedron_test PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(umb_tetrahedron_test PRIVATE GTest::gtest_main porebench_options)
gtest_discover_tests(umb_tetrahedron_test PROPERTIES LABELS unit)
