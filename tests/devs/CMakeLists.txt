scn_add_test(test_devs
  SOURCES test_atomic.cpp test_coupled.cpp test_gpt.cpp test_dynamic.cpp test_devstone.cpp
  DEPS scn::scn_devs scn::scn_devstone)
