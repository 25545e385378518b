#pragma once
// Definitions shared by the kernel's translation units; not installed.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scn/devs/coupled.hpp"
#include "scn/devs/simulator.hpp"

namespace scn::devs {

std::string demangle(const char* mangled);

/// A structure change requested during a step, applied after the step's transitions.
struct Simulator::PendingOp {
  enum class Kind : std::uint8_t { kAdd, kRemove, kCouple, kDecouple, kSelect };
  Kind kind = Kind::kAdd;
  Coupled* where = nullptr;
  std::unique_ptr<Model> model;       // kAdd
  Model* target = nullptr;            // kRemove
  PortBase* from = nullptr;           // kCouple, kDecouple
  PortBase* to = nullptr;
  CouplingKind coupling = CouplingKind::kInternal;
  std::vector<std::string> priority;  // kSelect
};

struct Simulator::ScheduledInput {
  Time time;
  std::uint64_t seq;
  PortBase* port;
  std::function<void()> push;
  // Heap order: earliest first, then in the order scheduled.
  bool operator<(const ScheduledInput& o) const noexcept {
    return time != o.time ? time > o.time : seq > o.seq;
  }
};

}  // namespace scn::devs
