# scn_sweep: sweep definition, Monte Carlo draws, aggregate, process pool and the MPI calls
# (free of the runtime; MPI optional).
add_library(scn_sweep STATIC sweep.cpp pool.cpp mpi.cpp)
add_library(scn::scn_sweep ALIAS scn_sweep)
target_include_directories(scn_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(scn_sweep PRIVATE nlohmann_json::nlohmann_json)
scn_warnings(scn_sweep)
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  # OMPI_SKIP_MPICXX: the C API only (not the removed C++ bindings) from a C++ file.
  target_compile_definitions(scn_sweep PRIVATE SCN_HAVE_MPI OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
  target_link_libraries(scn_sweep PRIVATE MPI::MPI_C)
  message(STATUS "scn sweep: MPI found (${MPI_C_LIBRARY_VERSION_STRING}): `mpirun scn sweep` spreads cases over ranks")
else()
  message(STATUS "scn sweep: MPI not found (install libopenmpi-dev): `scn sweep` runs on one machine only")
endif()
