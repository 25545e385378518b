# The sea environment: dispersion relation, Airy kinematics, spectra, environment checks.
scn_add_test(scn_env_tests SOURCES test_waves.cpp DEPS scn_env)
