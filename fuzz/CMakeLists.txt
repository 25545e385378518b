# libFuzzer target over the language front end: parse, resolve, checks and plan (and the
# text and JSON renderings of diagnostics and plans). Built only with SCN_FUZZ=ON and clang
# (preset `fuzz`); run with scripts/fuzz.sh.
add_executable(scn_fuzz scn_fuzz.cpp)
target_link_libraries(scn_fuzz PRIVATE scn::scn_dsl)
target_compile_definitions(scn_fuzz PRIVATE SCN_STDLIB_DIR="${PROJECT_SOURCE_DIR}/stdlib")
target_link_options(scn_fuzz PRIVATE -fsanitize=fuzzer)
