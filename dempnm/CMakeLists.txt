# placeholder until the module lands
add_library(porebench_pnm INTERFACE)
target_include_directories(porebench_pnm INTERFACE ${PROJECT_SOURCE_DIR})
