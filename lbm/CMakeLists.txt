# placeholder until the module lands
add_library(porebench_lbm INTERFACE)
target_include_directories(porebench_lbm INTERFACE ${PROJECT_SOURCE_DIR})
