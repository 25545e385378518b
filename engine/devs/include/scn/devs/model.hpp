#pragma once
// DEVS models: the atomic model ⟨X, Y, S, δext, δint, δconf, λ, ta⟩ and the coupled model
// ⟨X, Y, {Md}, EIC, EOC, IC, select⟩ of Parallel DEVS (Zeigler, Praehofer and Kim 2000).
//
// X and Y are the model's typed input and output ports. S is whatever members a subclass
// keeps. The simulator owns time: it calls the transition functions with the elapsed time e
// and asks ta() after each transition.

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "scn/devs/error.hpp"
#include "scn/devs/port.hpp"
#include "scn/devs/time.hpp"

namespace scn::devs {

class Coupled;
class Simulator;

/// How an atomic model changed state in one step.
enum class TransitionKind : std::uint8_t { kInternal, kExternal, kConfluent };

/// Counts of transitions of one atomic model (or summed over a run).
struct TransitionCounts {
  std::uint64_t internal = 0;
  std::uint64_t external = 0;
  std::uint64_t confluent = 0;
  [[nodiscard]] std::uint64_t total() const noexcept { return internal + external + confluent; }
};

class Model {
 public:
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  Model(Model&&) = delete;
  Model& operator=(Model&&) = delete;
  virtual ~Model();

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  /// Names from the root down, joined by '.', e.g. "top.scenario.A1".
  [[nodiscard]] std::string path() const;
  [[nodiscard]] Coupled* parent() const noexcept { return parent_; }
  [[nodiscard]] virtual bool is_atomic() const noexcept = 0;

  [[nodiscard]] const std::vector<PortBase*>& ports() const noexcept { return ports_; }
  /// The port called `name`, or nullptr.
  [[nodiscard]] PortBase* find_port(std::string_view name) const noexcept;
  /// The port called `name`; throws NameError listing the ports there are.
  [[nodiscard]] PortBase& port(std::string_view name) const;

  /// Adds a port owned by this model (for ports made at run time; fixed ports are usually
  /// members: `InPort<int> in{*this, "in"};`).
  template <class T>
  InPort<T>& add_in_port(std::string name) { return add_port<InPort<T>>(std::move(name)); }
  template <class T>
  OutPort<T>& add_out_port(std::string name) { return add_port<OutPort<T>>(std::move(name)); }

 protected:
  explicit Model(std::string name);

 private:
  friend class PortBase;
  friend class Coupled;
  friend class Simulator;

  template <class P>
  P& add_port(std::string name) {
    auto p = std::make_unique<P>(*this, std::move(name));
    P& ref = *p;
    owned_ports_.push_back(std::move(p));
    return ref;
  }
  void register_port(PortBase& p);

  std::string name_;
  Coupled* parent_ = nullptr;
  std::vector<PortBase*> ports_;
  std::vector<std::unique_ptr<PortBase>> owned_ports_;
};

/// An atomic model. Subclasses implement the four functions of the formalism; δconf defaults
/// to δint followed by δext with e = 0, as in Parallel DEVS.
class Atomic : public Model {
 public:
  [[nodiscard]] bool is_atomic() const noexcept final { return true; }

  /// Time of the last transition and of the next internal one (+inf when passive), valid
  /// once the model is part of a simulation.
  [[nodiscard]] Time last_time() const noexcept { return t_last_; }
  [[nodiscard]] Time next_time() const noexcept { return t_next_; }
  [[nodiscard]] const TransitionCounts& counts() const noexcept { return counts_; }

 protected:
  explicit Atomic(std::string name) : Model(std::move(name)) {}

  /// δint: the state after an internal event (at next_time()).
  virtual void delta_int() = 0;
  /// δext: the state after inputs arrive, `e` after the last transition. Inputs are the bags
  /// of this model's input ports.
  virtual void delta_ext(Time e) = 0;
  /// δconf: an internal event and inputs at the same time.
  virtual void delta_conf(Time e);
  /// λ: emits outputs just before an internal (or confluent) transition.
  virtual void output() = 0;
  /// ta: time to the next internal event from the current state; kInfinity for passive.
  [[nodiscard]] virtual Time ta() const = 0;

 private:
  friend class Simulator;

  Time t_last_ = 0.0;
  Time t_next_ = kInfinity;
  TransitionCounts counts_;
  std::uint32_t index_ = 0;     // position in the simulator's priority order
  bool imminent_ = false;
  bool has_input_ = false;
  bool attached_ = false;       // initialised by a simulator (t_last_, t_next_ valid)
};

}  // namespace scn::devs
