# The manifest types (settings, observables, dimensions): plain data with no dependency, for
# the language and the manifests of the shipped plug-ins.
add_library(scn_manifest_api INTERFACE)
add_library(scn::manifest_api ALIAS scn_manifest_api)
target_include_directories(scn_manifest_api INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:include>)
target_compile_features(scn_manifest_api INTERFACE cxx_std_20)
set_target_properties(scn_manifest_api PROPERTIES EXPORT_NAME manifest_api)

# Public plug-in API (header-only: what a plug-in includes) and the host (scn_plugin: the
# registry, Boost.DLL loading, search path).
add_library(scn_plugin_api INTERFACE)
add_library(scn::plugin_api ALIAS scn_plugin_api)
target_include_directories(scn_plugin_api INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)
target_compile_features(scn_plugin_api INTERFACE cxx_std_20)
# api.hpp includes the World; the plug-in's force elements derive from mbd::ForceElement.
target_link_libraries(scn_plugin_api INTERFACE $<BUILD_INTERFACE:scn_mbd> $<INSTALL_INTERFACE:scn::scn_mbd>
                                               Boost::headers)
set_target_properties(scn_plugin_api PROPERTIES EXPORT_NAME plugin_api)

scn_add_library(scn_plugin
  SOURCES src/registry.cpp src/host.cpp
  DEPS scn::plugin_api
  PRIVATE_DEPS Boost::headers ${CMAKE_DL_LIBS})
target_compile_definitions(scn_plugin PRIVATE BOOST_DLL_USE_STD_FS)
