# Parse + check benchmarks: a generated scenario of 10 000 actions and the examples.
add_executable(dsl_bench_gen generate_main.cpp)
scn_warnings(dsl_bench_gen)
if(benchmark_FOUND)
  add_executable(dsl_bench dsl_bench.cpp)
  target_link_libraries(dsl_bench PRIVATE scn::scn_dsl benchmark::benchmark)
  target_compile_definitions(dsl_bench PRIVATE SCN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  scn_warnings(dsl_bench)
endif()
