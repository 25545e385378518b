# One floating body with exact hydrostatics (box, 5 000-triangle mesh), calm and incident
# surface: time per force evaluation, per RK4 step of 10 ms, and speed against real time.
if(NOT benchmark_FOUND)
  message(STATUS "bench/marine: Google Benchmark not found, benchmark not built")
else()
  add_executable(scn_bench_hydrostatic bench_hydrostatic.cpp)
  target_link_libraries(scn_bench_hydrostatic PRIVATE scn_plugin scn_marine_static scn_forces_static scn_env scn_solve
                                                      scn_mbd benchmark::benchmark)
  scn_warnings(scn_bench_hydrostatic)
  target_compile_options(scn_bench_hydrostatic PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
