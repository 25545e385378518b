scn_add_test(scn_mbd_tests
  SOURCES test_spatial.cpp test_model.cpp test_algorithms.cpp test_added_inertia.cpp test_hybrid.cpp
  DEPS scn_mbd)
target_compile_options(scn_mbd_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
