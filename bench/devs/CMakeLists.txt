# DEVStone driver: scn-devstone --model LI|HI|HO|HOmod --width W --depth D [--json]
add_executable(scn-devstone devstone_main.cpp)
target_link_libraries(scn-devstone PRIVATE scn::scn_devstone nlohmann_json::nlohmann_json)
scn_warnings(scn-devstone)

# Sparse schedule: many atomics, few imminent at a time (cost per event against log n).
add_executable(scn-devs-sparse sparse_main.cpp)
target_link_libraries(scn-devs-sparse PRIVATE scn::scn_devs nlohmann_json::nlohmann_json)
scn_warnings(scn-devs-sparse)
