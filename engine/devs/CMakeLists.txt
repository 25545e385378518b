scn_add_library(scn_devs
  SOURCES src/model.cpp src/coupled.cpp src/simulator.cpp)

# DEVStone synthetic models: used by the kernel's tests and by bench/devs.
scn_add_library(scn_devstone SOURCES src/devstone.cpp DEPS scn_devs)
