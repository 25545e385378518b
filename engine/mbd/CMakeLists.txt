# scn_mbd: spatial algebra, multibody models, rigid-body algorithms, world and force elements.
scn_add_library(scn_mbd
  SOURCES src/model.cpp src/algorithms.cpp src/world.cpp src/forces.cpp
          src/profile.cpp
  DEPS Eigen3::Eigen)
# GCC 12 reports false maybe-uninitialized inside Eigen's AVX-512 kernels at -O3 -march=native.
target_compile_options(scn_mbd PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
