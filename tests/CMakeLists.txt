# Test suites, one folder per module; each registers its GoogleTest executables with ctest.
include(GoogleTest)
foreach(module dem pnm lbm harness reference)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
