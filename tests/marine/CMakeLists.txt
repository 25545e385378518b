# The marine plug-in (mooring, wind) and the engine wind field against public formulas.
scn_add_test(scn_marine_tests
  SOURCES test_mooring.cpp test_wind.cpp test_hydrostatic.cpp
  DEPS scn_test_scratch scn_plugin scn_marine_static scn_forces_static scn_env scn_solve scn_mbd)
target_compile_options(scn_marine_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
target_include_directories(scn_marine_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/marine)
