# Plug-in host tests: loading (build tree, install tree), every error message, lifetime, the
# shipped plug-ins' physics against reference answers, manifests against the language.

# Small broken libraries, each in its own folder so a folder scan sees only it.
set(broken_dir ${CMAKE_CURRENT_BINARY_DIR}/broken)
add_library(scn_test_no_entry MODULE broken/no_entry.cpp)
set_target_properties(scn_test_no_entry PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${broken_dir}/no_entry)
scn_add_plugin(scn_test_wrong_abi SOURCES broken/wrong_abi.cpp OUTPUT_DIRECTORY ${broken_dir}/wrong_abi)
target_compile_definitions(scn_test_wrong_abi PRIVATE BOOST_DLL_USE_STD_FS)
scn_add_plugin(scn_test_duplicate SOURCES broken/duplicate.cpp OUTPUT_DIRECTORY ${broken_dir}/duplicate)
scn_add_plugin(scn_test_twice SOURCES broken/twice.cpp OUTPUT_DIRECTORY ${broken_dir}/twice)
scn_add_plugin(scn_test_throwing SOURCES broken/throwing.cpp OUTPUT_DIRECTORY ${broken_dir}/throwing)
scn_add_plugin(scn_test_other_align SOURCES broken/other_align.cpp OUTPUT_DIRECTORY ${broken_dir}/other_align)
target_compile_definitions(scn_test_other_align PRIVATE EIGEN_MAX_STATIC_ALIGN_BYTES=0)
set(broken_libs scn_test_no_entry scn_test_wrong_abi scn_test_duplicate scn_test_twice scn_test_throwing
                scn_test_other_align)

scn_add_test(scn_plugin_tests
  SOURCES test_registry.cpp test_physics.cpp test_manifests.cpp test_support_module.cpp
  DEPS scn_test_scratch scn_plugin scn_actors_static scn_forces_static scn_solve scn_mbd scn_dsl GTest::gmock ${CMAKE_DL_LIBS})
target_compile_options(scn_plugin_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
target_compile_definitions(scn_plugin_tests PRIVATE
  SCN_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugins"
  SCN_TEST_BROKEN_DIR="${broken_dir}"
  SCN_TEST_SUFFIX="${CMAKE_SHARED_MODULE_SUFFIX}")
if(TARGET scn)
  target_compile_definitions(scn_plugin_tests PRIVATE SCN_CLI_PATH="$<TARGET_FILE:scn>")
  add_dependencies(scn_plugin_tests scn)
endif()
add_dependencies(scn_plugin_tests scn_actors scn_forces ${broken_libs})

# Motion drives and winch ramps, on the static builds of the shipped actor kinds.
scn_add_test(scn_drive_tests
  SOURCES test_drives.cpp
  DEPS scn_test_scratch scn_plugin scn_actors_static scn_forces_static scn_solve scn_mbd)
target_compile_options(scn_drive_tests PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized -Wno-restrict>)
target_compile_definitions(scn_drive_tests PRIVATE
  SCN_TEST_PLUGIN_DIR="${PROJECT_BINARY_DIR}/plugins"
  SCN_TEST_BROKEN_DIR="${broken_dir}"
  SCN_TEST_SUFFIX="${CMAKE_SHARED_MODULE_SUFFIX}")

# The out-of-tree example against an installed scn, from a clean folder.
if(TARGET scn)
  add_test(NAME plugin.install_and_example
           COMMAND ${CMAKE_COMMAND}
                   -DSCN_BINARY_DIR=${PROJECT_BINARY_DIR}
                   -DSCN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                   -DGENERATOR=${CMAKE_GENERATOR}
                   -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
                   "-DCXX_FLAGS=$<$<BOOL:${SCN_SANITIZE}>:-fsanitize=address,undefined>"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
  set_tests_properties(plugin.install_and_example PROPERTIES TIMEOUT 900)
endif()
