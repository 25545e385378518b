# The shipped plug-ins: one library per family, found by the host at <build>/plugins (this
# folder's binary dir) or <prefix>/lib/scn/plugins once installed.
add_subdirectory(manifests)
scn_add_plugin(scn_actors STATIC
  SOURCES actors/register.cpp actors/joint.cpp actors/wire.cpp actors/body.cpp actors/normal.cpp
  DEPS scn_shipped_manifests
  OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)
scn_add_plugin(scn_forces STATIC
  SOURCES forces/register.cpp forces/gravity.cpp forces/damper.cpp forces/contact.cpp forces/spring_damper.cpp forces/support.cpp
  DEPS scn_shipped_manifests
  OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)
foreach(t scn_actors scn_forces scn_actors_static scn_forces_static)
  # GCC 12 reports false maybe-uninitialized inside Eigen's AVX-512 kernels at -O3 -march=native.
  target_compile_options(${t} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endforeach()
# The marine family (mooring, wind; the sea's modules join it) in its own folder.
add_subdirectory(marine)
