#pragma once
// scn sweep: many runs of one scenario (docs/sweep.md). Free of any command-line library.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace scn::cli {

struct SweepOptions {
  std::string file;                      // the scenario
  std::string output_dir;                // -o (required)
  std::vector<std::string> grids;        // --grid name=first:last:count[unit]
  std::vector<std::string> lists;        // --list name=v1,v2,…
  std::vector<std::string> mcs;          // --mc name=normal(m,s) | uniform(a,b) | table(file)
  long long samples = -1;                // --samples (−1: not given)
  long long seed = -1;                   // --seed (−1: not given; default 1)
  bool paired = false;                   // --paired
  std::string sweep_file;                // --sweep FILE
  unsigned jobs = 0;                     // -j; 0: the number of cores (1 per rank under MPI)
  std::vector<std::string> sets;         // --set name=value, the same in every case
  std::string until, record;             // passed to every run as given
  bool hdf5 = false;
  bool quiet = false;
  std::vector<std::string> plugin_path;
};

// Exit code: 0 every case complete and no run failed, 1 some run failed (recorded in the
// aggregate) or the folder holds another sweep, 2 bad input, 130 interrupted (resumable).
int sweep(const SweepOptions& options, std::ostream& out, std::ostream& err);

}  // namespace scn::cli
