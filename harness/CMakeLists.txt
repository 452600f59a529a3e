# porebench_harness: scene reading, building only the declared models, outputs, suites and
# reports; `porebench`: the command line (harness/main.cpp). Uses every other module.
#
# Suites (suites/*.cpp) and metrics (Metrics*.cpp) are globbed, so a new suite needs no edit
# here: add the .cpp and its row in SuiteRegistry.cpp.
file(GLOB harness_suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suites/*.cpp)
file(GLOB harness_metric_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Metrics*.cpp)
file(GLOB harness_plot_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plots/*.py)

add_library(porebench_harness STATIC
  TomlTable.cpp
  SceneReader.cpp
  FluidRegistry.cpp
  ${harness_suite_sources}
  ${harness_metric_sources}
)
target_include_directories(porebench_harness PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(porebench_harness
  PUBLIC porebench_dem porebench_pnm porebench_lbm toml11::toml11 fmt::fmt
  PRIVATE porebench_options)
target_compile_definitions(porebench_harness PRIVATE
  POREBENCH_GIT_SHA="${POREBENCH_GIT_SHA}"
  POREBENCH_VERSION="${PROJECT_VERSION}"
  POREBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
