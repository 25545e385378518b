#pragma once
// Coupled model ⟨X, Y, {Md}, EIC, EOC, IC, select⟩.
//
// Components are owned by their coupled model. couple(from, to) makes the coupling kind from
// the ports' owners: this model's input → a component's input is EIC, a component's output →
// another (or the same) component's input is IC, a component's output → this model's output
// is EOC. `select` is the priority of components: simultaneous transitions, and the values
// in every bag, are ordered by it — earlier components first, depth first through the
// hierarchy. It defaults to the order in which components were added.
//
// Structure may change while a simulation runs (dynamic structure DEVS): a change made from
// inside a transition is applied after all transitions of that step; a change made between
// steps is applied at once. Removed components are destroyed after the step.

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "scn/devs/model.hpp"

namespace scn::devs {

enum class CouplingKind : std::uint8_t { kExternalInput, kInternal, kExternalOutput };

struct Coupling {
  PortBase* from;
  PortBase* to;
  CouplingKind kind;
};

class Coupled : public Model {
 public:
  explicit Coupled(std::string name) : Model(std::move(name)) {}
  ~Coupled() override;

  [[nodiscard]] bool is_atomic() const noexcept final { return false; }

  /// Adds a component; its name must be unique here. Returns a reference to it.
  template <class M>
  M& add(std::unique_ptr<M> m) {
    M& ref = *m;
    add_component(std::unique_ptr<Model>(std::move(m)));
    return ref;
  }
  template <class M, class... Args>
  M& emplace(Args&&... args) {
    return add(std::make_unique<M>(std::forward<Args>(args)...));
  }
  /// Removes a component with every coupling that touches it.
  void remove(std::string_view name);

  /// Couples two ports of the same value type (checked at compile time).
  template <class T>
  void couple(Port<T>& from, Port<T>& to) { couple_ports(from, to); }
  /// Couples two ports found by name; the value types are checked at run time.
  void couple(PortBase& from, PortBase& to);
  /// Couples "component.port" (or "port" for this model's own) by name.
  void couple(std::string_view from, std::string_view to);
  /// Removes one coupling; throws NameError when there is none.
  void decouple(PortBase& from, PortBase& to);

  /// select: components in priority order (first is highest). Names not listed keep their
  /// relative order after the listed ones.
  void select(const std::vector<std::string>& priority);

  [[nodiscard]] const std::vector<std::unique_ptr<Model>>& components() const noexcept {
    return components_;
  }
  [[nodiscard]] Model* find(std::string_view name) const noexcept;
  [[nodiscard]] Model& component(std::string_view name) const;
  [[nodiscard]] const std::vector<Coupling>& couplings() const noexcept { return couplings_; }

 private:
  friend class Simulator;

  void add_component(std::unique_ptr<Model> m);
  void couple_ports(PortBase& from, PortBase& to);
  void apply_add(std::unique_ptr<Model> m);
  void apply_remove(Model* gone);
  void apply_couple(PortBase& from, PortBase& to, CouplingKind kind);
  void apply_decouple(PortBase& from, PortBase& to);
  void apply_select(std::vector<std::string> priority);
  [[nodiscard]] CouplingKind classify(const PortBase& from, const PortBase& to) const;
  [[nodiscard]] PortBase& resolve_port(std::string_view dotted) const;

  // The simulator this model belongs to (set on the root and all descendants), or nullptr.
  Simulator* sim_ = nullptr;
  std::vector<std::unique_ptr<Model>> components_;
  std::unordered_map<std::string, Model*> by_name_;
  std::vector<Coupling> couplings_;
};

}  // namespace scn::devs
