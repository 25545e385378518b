#pragma once
// The few MPI calls a sweep needs (C API, OpenMPI or any MPI), behind a plain interface so
// that scn builds without MPI. MPI is started only when the process was launched by an MPI
// launcher (mpirun, mpiexec, srun with PMI/PMIx), so a plain `scn sweep` never touches it.
#include <cstdint>
#include <string>
#include <vector>

namespace scn::sweep::mpi {

/// True when scn was built with MPI.
bool available();
/// True when an MPI launcher started this process (its environment says so).
bool launched();

struct World {
  bool active = false;
  int rank = 0, size = 1;
};
/// MPI_Init (when available and launched) and the rank and size.
World start();
/// Rank 0's value to every rank.
void broadcast(int& value);
void broadcast(std::vector<std::uint32_t>& values);
void barrier();
void finish();
/// Ends every rank (after an error on one rank that the others cannot see).
[[noreturn]] void abort(int code);

}  // namespace scn::sweep::mpi
