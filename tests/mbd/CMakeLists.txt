scn_add_test(scn_mbd_tests
  SOURCES test_spatial.cpp test_model.cpp test_algorithms.cpp
  DEPS scn_mbd)
