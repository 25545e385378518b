# engine/io: the results a run writes (time series as CSV and HDF5, the event log, JSON
# files), each written under a temporary name and renamed when complete.
find_package(HDF5 REQUIRED COMPONENTS C)
scn_add_library(scn_io SOURCES src/files.cpp src/timeseries.cpp src/hdf5.cpp PRIVATE_DEPS HDF5::HDF5)
