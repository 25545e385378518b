# The sea environment: dispersion relation, Airy kinematics, spectra, environment checks.
scn_add_test(scn_env_tests SOURCES test_waves.cpp DEPS scn_env)
# The sea and air blocks of the language (front end only).
scn_add_test(scn_env_language_tests SOURCES test_language.cpp DEPS scn::scn_dsl)
