# DEM unit tests (LABELS unit): packings, contact laws against closed forms, engine invariants.
add_executable(dem_packing_tests PackingTest.cpp)
target_link_libraries(dem_packing_tests PRIVATE porebench_dem porebench_options GTest::gtest_main)
gtest_discover_tests(dem_packing_tests PROPERTIES LABELS unit)
add_executable(dem_contact_tests ContactTest.cpp)
target_link_libraries(dem_contact_tests PRIVATE porebench_dem porebench_options GTest::gtest_main)
gtest_discover_tests(dem_contact_tests PROPERTIES LABELS unit)
