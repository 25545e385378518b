# The shipped plug-ins: one library per family, found by the host at <build>/plugins (this
# folder's binary dir) or <prefix>/lib/scn/plugins once installed.
scn_add_plugin(scn_actors STATIC
  SOURCES actors/register.cpp actors/joint.cpp actors/wire.cpp actors/body.cpp actors/normal.cpp
  OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)
scn_add_plugin(scn_forces STATIC
  SOURCES forces/register.cpp forces/gravity.cpp forces/damper.cpp forces/contact.cpp forces/spring_damper.cpp
  OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)
foreach(t scn_actors scn_forces scn_actors_static scn_forces_static)
  # GCC 12 reports false maybe-uninitialized inside Eigen's AVX-512 kernels at -O3 -march=native.
  target_compile_options(${t} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endforeach()

# Marine force modules over the shared sea environment; hull meshes through Assimp.
find_package(assimp REQUIRED)
scn_add_plugin(scn_marine STATIC
  SOURCES marine/register.cpp marine/hydrostatic.cpp marine/hull.cpp
  DEPS assimp::assimp
  OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/plugins)
foreach(t scn_marine scn_marine_static)
  target_compile_options(${t} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endforeach()
