# porebench_lbm: the D3Q19 lattice Boltzmann fluid model (see lbm/Solver.hpp for the design).
# Uses only porebench_dem; lattice units never leave this library.
add_library(porebench_lbm STATIC Names.cpp Units.cpp Lattice.cpp Mapping.cpp MappingIncremental.cpp MappingSurface.cpp Solver.cpp Lubrication.cpp Permeability.cpp LbmFluidModel.cpp
            Params.cpp FieldSample.cpp MpiCommunicator.cpp)
target_include_directories(porebench_lbm PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(porebench_lbm PUBLIC porebench_dem OpenMP::OpenMP_CXX PRIVATE porebench_options)
if(MPI_CXX_FOUND)
  target_compile_definitions(porebench_lbm PRIVATE POREBENCH_HAVE_MPI)
  target_link_libraries(porebench_lbm PRIVATE MPI::MPI_CXX)
endif()
