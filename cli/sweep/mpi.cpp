#include "mpi.hpp"

#include <time.h>

#include <cstdlib>

#ifdef SCN_HAVE_MPI
#include <mpi.h>
#endif

namespace scn::sweep::mpi {

namespace {
bool g_active = false;

#ifdef SCN_HAVE_MPI
// Waits for a non-blocking collective without spinning: a rank that is done early must not
// take a core from the cases still running on the others.
void wait_politely(MPI_Request& request) {
  int done = 0;
  while (true) {
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    const timespec ts{0, 1'000'000};
    ::nanosleep(&ts, nullptr);
  }
}
#endif
}  // namespace

bool available() {
#ifdef SCN_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

World start() {
  World w;
#ifdef SCN_HAVE_MPI
  if (!launched()) return w;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  g_active = true;
  w.active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &w.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &w.size);
#endif
  return w;
}

void broadcast(int& value) {
#ifdef SCN_HAVE_MPI
  if (!g_active) return;
  MPI_Request r;
  MPI_Ibcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD, &r);
  wait_politely(r);
#else
  (void)value;
#endif
}

void broadcast(std::vector<std::uint32_t>& values) {
#ifdef SCN_HAVE_MPI
  if (!g_active) return;
  unsigned long long n = values.size();
  MPI_Request r;
  MPI_Ibcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD, &r);
  wait_politely(r);
  values.resize(static_cast<std::size_t>(n));
  if (n > 0) {
    MPI_Ibcast(values.data(), static_cast<int>(n), MPI_UINT32_T, 0, MPI_COMM_WORLD, &r);
    wait_politely(r);
  }
#else
  (void)values;
#endif
}

void barrier() {
#ifdef SCN_HAVE_MPI
  if (!g_active) return;
  MPI_Request r;
  MPI_Ibarrier(MPI_COMM_WORLD, &r);
  wait_politely(r);
#endif
}

void finish() {
#ifdef SCN_HAVE_MPI
  if (g_active) MPI_Finalize();
  g_active = false;
#endif
}

void abort(int code) {
#ifdef SCN_HAVE_MPI
  if (g_active) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace scn::sweep::mpi
