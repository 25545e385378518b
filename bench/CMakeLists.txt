# Benchmarks: never timed tests. One sub-folder per area.
find_package(benchmark QUIET)
scn_add_all_subdirectories()
