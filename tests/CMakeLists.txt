# One sub-folder of tests per source area, each with its own CMakeLists.txt.
# The floating sphere of radius 5 m (BEMIO HDF5) lives outside the tree; the tests that need it
# skip when it is not found.
set(SCN_SPHERE_H5 "" CACHE FILEPATH "BEMIO file of the floating sphere (sphere.h5)")
if(NOT SCN_SPHERE_H5)
  foreach(candidate ${PROJECT_SOURCE_DIR}/../shared/data/sphere.h5 ${PROJECT_SOURCE_DIR}/../../shared/data/sphere.h5)
    if(EXISTS ${candidate})
      get_filename_component(SCN_SPHERE_H5 ${candidate} ABSOLUTE)
      break()
    endif()
  endforeach()
endif()
scn_add_all_subdirectories()
