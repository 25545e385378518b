#pragma once
// The end reason of a run stopped by a signal: the CLI stores the signal number next to the
// interrupt flag (RunOptions::interrupt_signal) and summary.json says which one it was.
#include <csignal>
#include <string>

namespace scn::runtime {

inline std::string interrupt_reason(int signal) {
  switch (signal) {
    case SIGTERM: return "interrupted (SIGTERM)";
    case SIGHUP: return "interrupted (SIGHUP, terminal closed)";
    case SIGINT: return "interrupted (Ctrl-C)";
    default: return "interrupted (signal " + std::to_string(signal) + ")";
  }
}

}  // namespace scn::runtime
