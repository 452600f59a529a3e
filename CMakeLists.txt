# porebench: DEM-PNM vs DEM-LBM validation and benchmarking harness.
# Modules and the one-way dependency rule (dem <- dempnm, dem <- lbm, all <- harness) are
# described in README.md and ../shared/docs/design.md.
cmake_minimum_required(VERSION 3.25)
project(porebench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(POREBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POREBENCH_NATIVE "Optimise for the build machine (-march=native)" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(CHOLMOD REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# MPI is optional (issue 13): with it, `mpirun -np N porebench permeability --fluid lbm` splits the
# lattice into slabs (lbm/Decomposition.hpp); without it every run is one rank.
option(POREBENCH_MPI "Build the LBM slab decomposition over MPI when an MPI library is found" ON)
if(POREBENCH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()

add_library(porebench_options INTERFACE)
# -Wno-missing-field-initializers: the parameter tables (dem/Params.hpp) are designated
# initialisers that name only the fields a row sets; the others keep their member defaults.
target_compile_options(porebench_options INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(POREBENCH_NATIVE AND NOT POREBENCH_SANITIZE)
  target_compile_options(porebench_options INTERFACE -march=native)
endif()
# The sanitize build (tools/sanitize-tests.sh, issue 14): ASan + UBSan, any report fails. Its cost is
# kept to what CI affords (docs/harness.md "Reliability"): -g1 (line tables, enough for the reports'
# stack traces), -O1 (as the ASan documentation advises) except on the targets marked
# POREBENCH_SANITIZE_O0 below (the harness, its command line and its tests: parsing and files, where
# the build time goes and the run time does not), which get -O0. The later -O and -g win over the
# build type's.
if(POREBENCH_SANITIZE)
  target_compile_options(porebench_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                     -fno-sanitize-recover=undefined -g1
                                                     $<IF:$<BOOL:$<TARGET_PROPERTY:POREBENCH_SANITIZE_O0>>,-O0,-O1>)
  target_link_options(porebench_options INTERFACE -fsanitize=address,undefined)
endif()

enable_testing()
add_subdirectory(dem)
add_subdirectory(dempnm)
add_subdirectory(lbm)
add_subdirectory(harness)
add_subdirectory(tests)
add_subdirectory(bench)

if(POREBENCH_SANITIZE)
  set_target_properties(porebench_harness porebench harness_tests harness_fuzz_tests metrics_test reference_test
                        umb_tetrahedron_test PROPERTIES POREBENCH_SANITIZE_O0 ON)
endif()
