# scn sweep: the sweep library (definition, draws, expansion) and the command end to end.
scn_add_test(test_sweep SOURCES test_sweep.cpp test_sweep_cli.cpp
             DEPS scn::scn_sweep scn::scn_dsl nlohmann_json::nlohmann_json)
target_compile_definitions(test_sweep PRIVATE SCN_SWEEP_HOIST_SCN="${CMAKE_CURRENT_SOURCE_DIR}/hoist.scn")
if(TARGET scn)
  target_compile_definitions(test_sweep PRIVATE SCN_CLI_PATH="$<TARGET_FILE:scn>")
  add_dependencies(test_sweep scn)
endif()
find_package(MPI COMPONENTS C QUIET)
find_program(SCN_MPIRUN NAMES mpirun mpiexec)
# OpenMPI's ranks do not run under the sanitizers here (they die on a signal at start-up): the
# MPI case is tested in the optimised build.
if(MPI_C_FOUND AND SCN_MPIRUN AND NOT SCN_SANITIZE)
  target_compile_definitions(test_sweep PRIVATE SCN_MPIRUN="${SCN_MPIRUN}")
endif()
# A plug-in whose force module aborts its process: a sweep case that crashes.
scn_add_plugin(scn_test_abort_at SOURCES aborting_plugin.cpp OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/abort_plugin)
add_dependencies(test_sweep scn_test_abort_at)
target_compile_definitions(test_sweep PRIVATE SCN_TEST_ABORT_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/abort_plugin")
