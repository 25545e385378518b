# The marine plug-in (mooring, wind, hydrostatic, hydrodynamic, BEM readers) and the engine
# wind field against public formulas. The floating sphere of radius 5 m (BEMIO HDF5) lives
# outside the tree (SCN_SPHERE_H5, tests/CMakeLists.txt).
scn_add_test(scn_marine_tests
  SOURCES test_mooring.cpp test_lumped_line.cpp test_wind.cpp test_hydrostatic.cpp test_bem.cpp test_hydrodynamic.cpp
  DEPS scn_test_scratch scn_plugin scn_marine_static scn_forces_static scn_env scn_solve scn_mbd)
target_compile_options(scn_marine_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
target_include_directories(scn_marine_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/marine)
target_compile_definitions(scn_marine_tests PRIVATE SCN_SPHERE_H5="${SCN_SPHERE_H5}")
# The hydrodynamic module through the language and the runtime (the sphere's heave decay).
scn_add_test(scn_marine_scenario_tests SOURCES test_hydro_scenario.cpp
  DEPS scn_test_shipped)
target_include_directories(scn_marine_scenario_tests PRIVATE ${PROJECT_SOURCE_DIR}/plugins/marine)
target_compile_definitions(scn_marine_scenario_tests PRIVATE SCN_SPHERE_H5="${SCN_SPHERE_H5}")
target_compile_options(scn_marine_scenario_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
