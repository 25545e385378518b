# One sub-folder of tests per source area, each with its own CMakeLists.txt.
scn_add_all_subdirectories()
