# scn_mbd: spatial algebra, multibody models, rigid-body algorithms, world and force elements.
scn_add_library(scn_mbd
  SOURCES src/model.cpp src/algorithms.cpp src/world.cpp src/forces.cpp
  DEPS Eigen3::Eigen)
