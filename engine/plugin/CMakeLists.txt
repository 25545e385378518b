# Public plug-in API. For now only the plain-data manifest types that the language checker
# reads; the loader (Boost.DLL host) joins later.
add_library(scn_plugin_api INTERFACE)
add_library(scn::plugin_api ALIAS scn_plugin_api)
target_include_directories(scn_plugin_api INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                    $<INSTALL_INTERFACE:include>)
target_compile_features(scn_plugin_api INTERFACE cxx_std_20)
