# porebench_dem: the shared DEM engine (Simulation and its parts: ParticleStore, NeighbourList,
# ContactKernel with the laws of contact/, Integrator), packings (PackingGenerator, PackingIo) and
# the shared contracts (Vec3, Packing, Scene, FluidModel). Uses no other project module.
add_library(porebench_dem STATIC
  Params.cpp
  Effects.cpp
  TimeStep.cpp
  PackingIo.cpp
  PackingGenerator.cpp
  ParticleStore.cpp
  NeighbourList.cpp
  ContactKernel.cpp
  Integrator.cpp
  Simulation.cpp
)
target_include_directories(porebench_dem PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(porebench_dem PUBLIC OpenMP::OpenMP_CXX PRIVATE porebench_options)
# -fno-math-errno lets sqrt compile to one instruction (no errno branch); results are unchanged.
target_compile_options(porebench_dem PRIVATE $<$<CONFIG:Release>:-O3> -fno-math-errno)
