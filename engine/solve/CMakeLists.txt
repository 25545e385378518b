# scn_solve: integrators (fixed-step, HHT-α, SUNDIALS CVODE/ARKODE) and state events.
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
scn_add_library(scn_solve
  SOURCES src/integrator.cpp src/fixed_step.cpp src/sundials.cpp src/factory.cpp src/events.cpp src/statics.cpp
  DEPS scn_mbd
  PRIVATE_DEPS SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
               SUNDIALS::sunlinsoldense)
# GCC 12 reports false maybe-uninitialized inside Eigen's AVX-512 kernels at -O3 -march=native.
target_compile_options(scn_solve PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
