# Install tree and CMake package for plug-in authors:
#   <prefix>/bin/scn
#   <prefix>/include/scn/{mbd,plugin}/*.hpp          headers a plug-in includes
#   <prefix>/lib/libscn_mbd.a, libscn_plugin.a        engine libraries a plug-in (or host) links
#   <prefix>/lib/scn/plugins/lib*.so                  shipped plug-ins (found relative to bin/scn)
#   <prefix>/lib/cmake/scn/scnConfig.cmake            find_package(scn): scn::plugin_api,
#                                                     scn::scn_mbd, scn::scn_plugin, scn_add_plugin()
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SCN_INSTALL_CMAKEDIR lib/cmake/scn)
set(SCN_INSTALL_PLUGINDIR lib/scn/plugins)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/mbd/include/scn/mbd ${PROJECT_SOURCE_DIR}/engine/plugin/include/scn/plugin
        DESTINATION include/scn FILES_MATCHING PATTERN "*.hpp")
install(TARGETS scn_mbd scn_plugin_api scn_plugin EXPORT scnTargets
        ARCHIVE DESTINATION lib LIBRARY DESTINATION lib INCLUDES DESTINATION include)
install(EXPORT scnTargets NAMESPACE scn:: DESTINATION ${SCN_INSTALL_CMAKEDIR})
if(TARGET scn_actors)
  install(TARGETS scn_actors scn_forces scn_marine LIBRARY DESTINATION ${SCN_INSTALL_PLUGINDIR})
endif()
if(TARGET scn)
  install(TARGETS scn RUNTIME DESTINATION bin)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/stdlib/ DESTINATION share/scn/stdlib)

# The options that change the plug-in ABI (-march and friends set Eigen's alignment; EIGEN_*
# defines), handed to plug-ins built with find_package(scn) + scn_add_plugin.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _scn_bt)
separate_arguments(_scn_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_scn_bt}}")
set(SCN_ABI_CXX_FLAGS "")
foreach(_f IN LISTS _scn_flags)
  if(_f MATCHES "^-march=|^-mtune=|^-mavx|^-msse|^-mfma|^-mno-|^-DEIGEN_")
    list(APPEND SCN_ABI_CXX_FLAGS "${_f}")
  endif()
endforeach()

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/scnConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/scnConfig.cmake INSTALL_DESTINATION ${SCN_INSTALL_CMAKEDIR}
                              PATH_VARS SCN_INSTALL_PLUGINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/scnConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/scnConfig.cmake ${PROJECT_BINARY_DIR}/scnConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/ScnPlugin.cmake
        DESTINATION ${SCN_INSTALL_CMAKEDIR})
