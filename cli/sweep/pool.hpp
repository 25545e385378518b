#pragma once
// Runs jobs as child processes (fork, then exec of a command line), at most `jobs` at a
// time. A child that crashes is only that job's failure. Stop (Ctrl-C, SIGTERM): no new job
// starts, the running ones get SIGINT and are waited for.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace scn::sweep {

struct Job {
  std::vector<std::string> argv;  // argv[0] is the executable's path
  std::string log_path;           // the child's stdout and stderr
};

/// Calls `done(index, wait_status)` in the parent as each job ends (wait_status as from
/// waitpid) and `tick(running)` about every 0.2 s. Returns false when stopped early.
bool run_jobs(const std::vector<Job>& jobs, unsigned parallel, const std::atomic<bool>& stop,
              const std::function<bool(std::size_t)>& prepare,
              const std::function<void(std::size_t, int)>& done, const std::function<void(std::size_t)>& tick);

}  // namespace scn::sweep
