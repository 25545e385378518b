#include "pool.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>

namespace scn::sweep {

namespace {

pid_t spawn(const Job& job) {
  std::vector<char*> args;
  for (const auto& a : job.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid != 0) return pid;
  // Child: only async-signal-safe calls until exec.
  const int fd = ::open(job.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    ::dup2(fd, STDOUT_FILENO);
    ::dup2(fd, STDERR_FILENO);
    ::close(fd);
  }
  const int null = ::open("/dev/null", O_RDONLY);
  if (null >= 0) {
    ::dup2(null, STDIN_FILENO);
    ::close(null);
  }
  ::execv(args[0], args.data());
  ::_exit(127);
}

}  // namespace

bool run_jobs(const std::vector<Job>& jobs, unsigned parallel, const std::atomic<bool>& stop,
              const std::function<bool(std::size_t)>& prepare,
              const std::function<void(std::size_t, int)>& done, const std::function<void(std::size_t)>& tick) {
  if (parallel == 0) parallel = 1;
  struct Running {
    pid_t pid;
    std::size_t index;
    bool signalled;
  };
  std::vector<Running> running;
  std::size_t next = 0;
  auto last_tick = std::chrono::steady_clock::now();
  while (true) {
    while (!stop.load() && next < jobs.size() && running.size() < parallel) {
      const std::size_t i = next++;
      if (!prepare(i)) continue;
      const pid_t pid = spawn(jobs[i]);
      if (pid < 0) {
        done(i, -1);
        continue;
      }
      running.push_back({pid, i, false});
    }
    if (running.empty()) break;
    bool reaped = false;
    for (std::size_t k = 0; k < running.size();) {
      if (stop.load() && !running[k].signalled) {
        ::kill(running[k].pid, SIGINT);
        running[k].signalled = true;
      }
      int status = 0;
      const pid_t r = ::waitpid(running[k].pid, &status, WNOHANG);
      if (r == running[k].pid) {
        const std::size_t i = running[k].index;
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
        done(i, status);
        reaped = true;
      } else {
        ++k;
      }
    }
    if (!reaped) {
      // Polling each own child (not waitpid(-1)): an MPI library may have children too.
      const timespec ts{0, 2'000'000};
      ::nanosleep(&ts, nullptr);
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_tick > std::chrono::milliseconds(200)) {
      last_tick = now;
      tick(running.size());
    }
  }
  tick(0);
  return !stop.load();
}

}  // namespace scn::sweep
