# scn_add_plugin(<name> SOURCES ... [DEPS ...] [STATIC] [OUTPUT_DIRECTORY <dir>])
#
# Builds a scn plug-in as a loadable module lib<name>.so with hidden visibility (only the
# entry points of SCN_PLUGIN_REGISTER are exported). With STATIC it also builds
# <name>_static from the same sources, registering through scn_plugin_register_<name>
# (SCN_PLUGIN_STATIC_ENTRY(<name>)), for tests that need no dlopen.
# Used in the scn tree and, installed, by out-of-tree plug-ins after find_package(scn).
function(scn_add_plugin name)
  cmake_parse_arguments(A "STATIC" "OUTPUT_DIRECTORY" "SOURCES;DEPS" ${ARGN})
  add_library(${name} MODULE ${A_SOURCES})
  target_link_libraries(${name} PRIVATE scn::plugin_api ${A_DEPS})
  set_target_properties(${name} PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                                           POSITION_INDEPENDENT_CODE ON)
  # Installed scn: its ABI-relevant options (-march=...), so that the plug-in's Eigen alignment
  # matches (scn checks it when loading).
  if(SCN_CXX_FLAGS)
    target_compile_options(${name} PRIVATE ${SCN_CXX_FLAGS})
  endif()
  # No STB_GNU_UNIQUE symbols: they would make the library impossible to unload.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  # Static libraries linked in (scn_mbd, ...) stay private to the plug-in.
  target_link_options(${name} PRIVATE "LINKER:--exclude-libs,ALL")
  if(A_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${A_OUTPUT_DIRECTORY}")
  endif()
  if(COMMAND scn_warnings)
    scn_warnings(${name})
  endif()
  if(A_STATIC)
    add_library(${name}_static STATIC ${A_SOURCES})
    target_link_libraries(${name}_static PUBLIC scn::plugin_api ${A_DEPS})
    target_compile_definitions(${name}_static PRIVATE SCN_PLUGIN_STATIC SCN_PLUGIN_NAME=${name})
    if(SCN_CXX_FLAGS)
      target_compile_options(${name}_static PRIVATE ${SCN_CXX_FLAGS})
    endif()
    if(COMMAND scn_warnings)
      scn_warnings(${name}_static)
    endif()
  endif()
endfunction()
