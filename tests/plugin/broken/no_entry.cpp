// A shared library that is not a scn plug-in: no SCN_PLUGIN_REGISTER.
extern "C" __attribute__((visibility("default"))) int scn_test_something() { return 7; }
