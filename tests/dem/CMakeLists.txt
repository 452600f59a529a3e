# DEM unit tests (LABELS unit): packings, contact laws against closed forms, engine invariants.
# OMP_WAIT_POLICY=passive: on an oversubscribed machine (ctest -j2 on 2 cores, other jobs) spinning
# OpenMP barriers made a 2-thread run 100x slower than one thread (measured: 101 s vs 0.8 s passive).
add_executable(dem_packing_tests PackingTest.cpp)
target_link_libraries(dem_packing_tests PRIVATE porebench_dem porebench_options GTest::gtest_main)
gtest_discover_tests(dem_packing_tests PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive)
add_executable(dem_contact_tests ContactTest.cpp)
target_link_libraries(dem_contact_tests PRIVATE porebench_dem porebench_options GTest::gtest_main)
gtest_discover_tests(dem_contact_tests PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive)
add_executable(dem_system_tests SystemTest.cpp)
target_link_libraries(dem_system_tests PRIVATE porebench_dem porebench_options GTest::gtest_main)
gtest_discover_tests(dem_system_tests PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=passive)
