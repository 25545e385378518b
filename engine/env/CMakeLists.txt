# scn_env: the sea and air environment as engine services (wave field, wind field) and the
# builder from the plain specs (include/scn/env/spec.hpp) to plugin::Environment.
#
# scn_env_spec is header-only plain data (the specs and plugin/environment.hpp): the language
# front end fills it without linking the multibody library.
add_library(scn_env_spec INTERFACE)
add_library(scn::env_spec ALIAS scn_env_spec)
target_include_directories(scn_env_spec INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/engine/plugin/include>)
target_compile_features(scn_env_spec INTERFACE cxx_std_20)

scn_add_library(scn_env SOURCES src/waves.cpp src/wind.cpp src/environment.cpp DEPS scn::env_spec)
add_library(scn::env ALIAS scn_env)
