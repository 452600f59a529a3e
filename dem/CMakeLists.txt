# placeholder until the module lands
add_library(porebench_dem INTERFACE)
target_include_directories(porebench_dem INTERFACE ${PROJECT_SOURCE_DIR})
