cmake_minimum_required(VERSION 3.25)
project(scn VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Event-based scenario engine for multibody simulation of heavy lifting in shipyards")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # plug-ins link the engine libraries

option(SCN_BUILD_TESTS "Build the unit tests" ON)
option(SCN_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(SCN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SCN_WERROR "Treat warnings in project code as errors" ON)
option(SCN_FUZZ "Build the libFuzzer target fuzz/scn_fuzz (clang; preset fuzz)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SCN_CCACHE ccache)
if(SCN_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SCN_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(ScnHelpers)
include(ScnPlugin)

if(SCN_FUZZ)
  # Everything instrumented for coverage and checked by ASan + UBSan; only scn_fuzz links
  # the libFuzzer driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SCN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)

if(SCN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Layers, lowest first. Each folder owns its CMakeLists.txt.
add_subdirectory(engine)
scn_add_subdirectory_if_present(dsl)
scn_add_subdirectory_if_present(plugins)
scn_add_subdirectory_if_present(runtime)
scn_add_subdirectory_if_present(cli)
include(ScnInstall)
# The floating sphere of radius 5 m (BEMIO HDF5), outside the tree, for the tests and the
# benchmarks that need it (they skip when it is not found).
set(SCN_SPHERE_H5 "" CACHE FILEPATH "BEMIO file of the floating sphere (sphere.h5)")
if(NOT SCN_SPHERE_H5)
  foreach(candidate ${PROJECT_SOURCE_DIR}/../shared/data/sphere.h5 ${PROJECT_SOURCE_DIR}/../../shared/data/sphere.h5)
    if(EXISTS ${candidate})
      get_filename_component(SCN_SPHERE_H5 ${candidate} ABSOLUTE)
      break()
    endif()
  endforeach()
endif()
if(SCN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(SCN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SCN_FUZZ)
  add_subdirectory(fuzz)
endif()
