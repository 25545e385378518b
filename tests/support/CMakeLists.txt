# What the tests share: scratch folders and paths (scn_test_scratch); the shipped plug-ins
# linked statically with the language's manifests and the runtime's factories (scn_test_shipped).
add_library(scn_test_scratch INTERFACE)
target_include_directories(scn_test_scratch INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(scn_test_scratch INTERFACE GTest::gtest)
add_library(scn_test_shipped INTERFACE)
target_link_libraries(scn_test_shipped INTERFACE scn_test_scratch scn::scn_runtime scn_plugin scn_actors_static
                      scn_forces_static scn_marine_static)
