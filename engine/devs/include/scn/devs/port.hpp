#pragma once
// Typed ports. A port carries values of exactly one type T; coupling two ports of different
// types does not compile (the templated Coupled::couple) or, through the untyped overload,
// throws CouplingError naming both ports.
//
// Each port holds a bag: the values emitted on it (output) or received by it (input) during
// the current simulation step. The simulator empties the bags after every step.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <sstream>
#include <utility>
#include <vector>

#include "scn/devs/time.hpp"

namespace scn::devs {

class Atomic;
class Model;
class Simulator;

enum class PortDirection : unsigned char { kInput, kOutput };

class PortBase {
 public:
  PortBase(const PortBase&) = delete;
  PortBase& operator=(const PortBase&) = delete;
  virtual ~PortBase() = default;

  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] Model& owner() const noexcept { return *owner_; }
  [[nodiscard]] PortDirection direction() const noexcept { return direction_; }
  [[nodiscard]] bool is_input() const noexcept { return direction_ == PortDirection::kInput; }
  [[nodiscard]] std::type_index value_type() const noexcept { return type_; }
  /// "model.sub.port": the owner's full path and the port name.
  [[nodiscard]] std::string full_name() const;

  [[nodiscard]] virtual std::size_t size() const noexcept = 0;
  [[nodiscard]] bool empty() const noexcept { return size() == 0; }
  /// Text of value i, for traces; "<T>" where the type has no operator<<.
  [[nodiscard]] virtual std::string describe(std::size_t i) const = 0;

 protected:
  PortBase(Model& owner, std::string name, PortDirection direction, std::type_index type);

 private:
  friend class Simulator;
  friend class Coupled;
  template <class T>
  friend class Port;

  virtual void clear_bag() noexcept = 0;
  virtual void reserve_bag(std::size_t n) = 0;
  /// Appends this port's bag to the bag of each port in routes_ (all of the same T) and
  /// appends to `filled` every destination whose bag was empty before.
  virtual void deliver(std::vector<PortBase*>& filled) = 0;

  // Hot during a step: read for every message.
  // For atomic output ports and root input ports: the atomic input ports (and root output
  // ports) reached through the coupling hierarchy. Rebuilt after a structure change.
  std::vector<PortBase*> routes_;
  // Where an output port announces that its bag became non-empty (set by the simulator).
  std::vector<PortBase*>* emitted_ = nullptr;
  // The owner when it is an atomic model in a simulation (set by the simulator), else null.
  Atomic* atomic_ = nullptr;
  unsigned long long routes_epoch_ = 0;

  // Cold: structure.
  Model* owner_;
  std::string name_;
  std::type_index type_;
  PortDirection direction_;
  // Couplings that start at this port (EIC from a coupled input, IC/EOC from an output).
  std::vector<PortBase*> links_;
};

namespace detail {
template <class T, class = void>
struct Streamable : std::false_type {};
template <class T>
struct Streamable<T, std::void_t<decltype(std::declval<std::ostream&>() << std::declval<const T&>())>>
    : std::true_type {};
}  // namespace detail

template <class T>
class Port : public PortBase {
 public:
  using value_type = T;

  Port(Model& owner, std::string name, PortDirection direction)
      : PortBase(owner, std::move(name), direction, std::type_index(typeid(T))) {}

  /// The values in this step's bag, in delivery order.
  [[nodiscard]] std::span<const T> values() const noexcept { return bag_; }
  [[nodiscard]] std::size_t size() const noexcept final { return bag_.size(); }
  [[nodiscard]] std::string describe(std::size_t i) const final {
    if constexpr (detail::Streamable<T>::value) {
      std::ostringstream os;
      os << bag_[i];
      return os.str();
    } else {
      return "<value>";
    }
  }

 protected:
  friend class Simulator;
  template <class U>
  void push(U&& v) {
    if (bag_.empty() && emitted_ != nullptr) emitted_->push_back(this);
    bag_.push_back(std::forward<U>(v));
  }

 private:
  void clear_bag() noexcept final { bag_.clear(); }
  void reserve_bag(std::size_t n) final { bag_.reserve(n); }
  void deliver(std::vector<PortBase*>& filled) final {
    for (PortBase* r : routes_) {
      auto& dst = static_cast<Port<T>&>(*r);
      if (dst.bag_.empty()) filled.push_back(r);
      dst.bag_.insert(dst.bag_.end(), bag_.begin(), bag_.end());
    }
  }

  std::vector<T> bag_;
};

/// An input port: read its values() in δext / δconf.
template <class T>
class InPort final : public Port<T> {
 public:
  InPort(Model& owner, std::string name) : Port<T>(owner, std::move(name), PortDirection::kInput) {}
};

/// An output port: emit() values from λ (the output function).
template <class T>
class OutPort final : public Port<T> {
 public:
  OutPort(Model& owner, std::string name)
      : Port<T>(owner, std::move(name), PortDirection::kOutput) {}
  void emit(const T& v) { this->push(v); }
  void emit(T&& v) { this->push(std::move(v)); }
};

}  // namespace scn::devs
