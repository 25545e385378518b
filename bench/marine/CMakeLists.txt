# Catenary solves (cold, warm-started) and a body on 8 catenary lines at a 10 ms RK4 step.
if(NOT benchmark_FOUND)
  message(STATUS "bench/marine: Google Benchmark not found, benchmark not built")
else()
  add_executable(scn_bench_marine bench_marine.cpp)
  target_link_libraries(scn_bench_marine PRIVATE scn_plugin scn_marine_static scn_forces_static scn_solve scn_mbd
                                                 benchmark::benchmark)
  target_include_directories(scn_bench_marine PRIVATE ${PROJECT_SOURCE_DIR}/plugins/marine)
  scn_warnings(scn_bench_marine)
  target_compile_options(scn_bench_marine PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
endif()
if(benchmark_FOUND)
  add_executable(scn_bench_hydrostatic bench_hydrostatic.cpp)
  target_link_libraries(scn_bench_hydrostatic PRIVATE scn_plugin scn_marine_static scn_forces_static scn_env scn_solve
                                                      scn_mbd benchmark::benchmark)
  scn_warnings(scn_bench_hydrostatic)
  target_compile_options(scn_bench_hydrostatic PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
