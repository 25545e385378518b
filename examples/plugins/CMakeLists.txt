# An actor plug-in built outside the scn tree, against an installed scn:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<scn prefix> && cmake --build build
#   scn plugins --plugin-path build
#   scn lint --plugin-path build winch.scn
cmake_minimum_required(VERSION 3.25)
project(scn_winch_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(scn 0.1 REQUIRED)

# lib tension_winch.so, hidden visibility, only the SCN_PLUGIN_REGISTER entry points exported.
scn_add_plugin(tension_winch SOURCES tension_winch.cpp)
set_target_properties(tension_winch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
