# Small helpers shared by every folder of the build.

# Warnings for project code (not for third-party headers, which come in as SYSTEM).
function(scn_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           -Wnull-dereference -Wimplicit-fallthrough)
  # GCC 12 reports -Wrestrict for `"x" + std::to_string(n)` at -O3 (GCC bug 105329, a false
  # positive inside libstdc++); the warning stays on for other compilers.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  # GCC 12 at -O3 -march=native on an AVX2 machine reports -Warray-bounds for Eigen's packet
  # loads of a Vec3 into a dynamic block (`v6 << a, b`, `m.block(..) = v3`): the packet path
  # is guarded by a size check the warning does not see. Off for GCC only.
  target_compile_options(${target} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  if(SCN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# scn_add_library(name [STATIC|SHARED] SOURCES ... [DEPS ...]) for an engine layer laid out as
# <dir>/include/scn/<layer>/*.hpp and <dir>/src/*.cpp.
function(scn_add_library name)
  cmake_parse_arguments(A "STATIC;SHARED" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  set(kind STATIC)
  if(A_SHARED)
    set(kind SHARED)
  endif()
  add_library(${name} ${kind} ${A_SOURCES})
  add_library(scn::${name} ALIAS ${name})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:include>)
  target_link_libraries(${name} PUBLIC ${A_DEPS} PRIVATE ${A_PRIVATE_DEPS})
  scn_warnings(${name})
endfunction()

# scn_add_test(name SOURCES a.cpp b.cpp DEPS lib...): one GoogleTest executable, its tests
# discovered into ctest.
function(scn_add_test name)
  cmake_parse_arguments(A "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${A_SOURCES})
  target_link_libraries(${name} PRIVATE ${A_DEPS} GTest::gtest GTest::gtest_main)
  scn_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SCN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

macro(scn_add_subdirectory_if_present dir)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endmacro()

# Adds every immediate sub-folder that has a CMakeLists.txt, in name order.
function(scn_add_all_subdirectories)
  file(GLOB children RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*")
  list(SORT children)
  foreach(child IN LISTS children)
    if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${child}" AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt")
      add_subdirectory(${child})
    endif()
  endforeach()
endfunction()
