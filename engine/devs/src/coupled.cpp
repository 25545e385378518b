#include <algorithm>

#include "internal.hpp"

namespace scn::devs {

namespace {
const char* direction_word(const PortBase& p) { return p.is_input() ? "input" : "output"; }
}  // namespace

Coupled::~Coupled() = default;

Model* Coupled::find(std::string_view name) const noexcept {
  auto it = by_name_.find(std::string(name));
  return it == by_name_.end() ? nullptr : it->second;
}

Model& Coupled::component(std::string_view name) const {
  if (Model* m = find(name)) return *m;
  std::string known;
  for (const auto& c : components_) known += (known.empty() ? "" : ", ") + c->name();
  throw NameError("coupled model '" + path() + "' has no component '" + std::string(name) +
                  "' (components: " + (known.empty() ? "none" : known) + ")");
}

void Coupled::add_component(std::unique_ptr<Model> m) {
  if (!m) throw ModelError("coupled model '" + path() + "': cannot add a null component");
  if (m->parent_ != nullptr) {
    throw ModelError("model '" + m->path() + "' already belongs to a coupled model");
  }
  if (by_name_.count(m->name()) != 0) {
    throw NameError("coupled model '" + path() + "' already has a component named '" +
                    m->name() + "'");
  }
  m->parent_ = this;
  by_name_.emplace(m->name(), m.get());
  if (sim_ != nullptr && sim_->in_step()) {
    Simulator::PendingOp op;
    op.kind = Simulator::PendingOp::Kind::kAdd;
    op.where = this;
    op.model = std::move(m);
    sim_->defer(std::move(op));
  } else {
    apply_add(std::move(m));
  }
}

void Coupled::apply_add(std::unique_ptr<Model> m) {
  components_.push_back(std::move(m));
  if (sim_ != nullptr) sim_->structure_changed();
}

void Coupled::remove(std::string_view name) {
  Model& m = component(name);  // throws with the known names
  by_name_.erase(m.name());
  if (sim_ != nullptr && sim_->in_step()) {
    Simulator::PendingOp op;
    op.kind = Simulator::PendingOp::Kind::kRemove;
    op.where = this;
    op.target = &m;
    sim_->defer(std::move(op));
  } else {
    apply_remove(&m);
  }
}

void Coupled::apply_remove(Model* gone) {
  auto it = std::find_if(components_.begin(), components_.end(),
                         [&](const auto& c) { return c.get() == gone; });
  if (it == components_.end()) return;
  // Couplings into the component are stored on their source ports; those out of it go with it.
  for (const Coupling& c : couplings_) {
    if (&c.to->owner() == gone && &c.from->owner() != gone) {
      auto& links = c.from->links_;
      links.erase(std::remove(links.begin(), links.end(), c.to), links.end());
    }
  }
  couplings_.erase(std::remove_if(couplings_.begin(), couplings_.end(),
                                  [&](const Coupling& c) {
                                    return &c.from->owner() == gone || &c.to->owner() == gone;
                                  }),
                   couplings_.end());
  std::unique_ptr<Model> owned = std::move(*it);
  components_.erase(it);
  if (sim_ != nullptr) {
    sim_->structure_changed();
    sim_->retire(std::move(owned));
  }
}

CouplingKind Coupled::classify(const PortBase& from, const PortBase& to) const {
  auto where = [&](const PortBase& p) -> std::string {
    return "'" + p.full_name() + "' (" + direction_word(p) + ")";
  };
  auto fail = [&](const std::string& why) {
    throw CouplingError("cannot couple " + where(from) + " to " + where(to) + " in '" + path() +
                        "': " + why);
  };
  if (from.value_type() != to.value_type()) {
    fail("the value types differ (" + demangle(from.value_type().name()) + " and " +
         demangle(to.value_type().name()) + ")");
  }
  auto is_component = [&](const Model& m) { return m.parent_ == this && find(m.name()) == &m; };
  const Model& fo = from.owner();
  const Model& to_owner = to.owner();
  if (&fo != this && !is_component(fo)) {
    fail("'" + fo.path() + "' is neither '" + path() + "' nor one of its components");
  }
  if (&to_owner != this && !is_component(to_owner)) {
    fail("'" + to_owner.path() + "' is neither '" + path() + "' nor one of its components");
  }
  if (&fo == this) {
    if (!from.is_input()) fail("a coupling from this model must start at one of its inputs");
    if (&to_owner == this) fail("an input may not be coupled straight to an output of the same model");
    if (!to.is_input()) fail("an external input coupling must end at a component's input");
    return CouplingKind::kExternalInput;
  }
  if (from.is_input()) fail("a coupling from a component must start at one of its outputs");
  if (&to_owner == this) {
    if (to.is_input()) fail("an external output coupling must end at an output of this model");
    return CouplingKind::kExternalOutput;
  }
  if (!to.is_input()) fail("an internal coupling must end at a component's input");
  return CouplingKind::kInternal;
}

void Coupled::couple(PortBase& from, PortBase& to) { couple_ports(from, to); }

PortBase& Coupled::resolve_port(std::string_view dotted) const {
  auto dot = dotted.find('.');
  if (dot == std::string_view::npos) return port(dotted);
  return component(dotted.substr(0, dot)).port(dotted.substr(dot + 1));
}

void Coupled::couple(std::string_view from, std::string_view to) {
  couple_ports(resolve_port(from), resolve_port(to));
}

void Coupled::couple_ports(PortBase& from, PortBase& to) {
  CouplingKind kind = classify(from, to);
  if (std::find(from.links_.begin(), from.links_.end(), &to) != from.links_.end()) {
    throw CouplingError("'" + from.full_name() + "' is already coupled to '" + to.full_name() +
                        "' in '" + path() + "'");
  }
  if (sim_ != nullptr && sim_->in_step()) {
    Simulator::PendingOp op;
    op.kind = Simulator::PendingOp::Kind::kCouple;
    op.where = this;
    op.from = &from;
    op.to = &to;
    op.coupling = kind;
    sim_->defer(std::move(op));
  } else {
    apply_couple(from, to, kind);
  }
}

void Coupled::apply_couple(PortBase& from, PortBase& to, CouplingKind kind) {
  couplings_.push_back(Coupling{&from, &to, kind});
  from.links_.push_back(&to);
  if (sim_ != nullptr) sim_->structure_changed();
}

void Coupled::decouple(PortBase& from, PortBase& to) {
  auto it = std::find_if(couplings_.begin(), couplings_.end(),
                         [&](const Coupling& c) { return c.from == &from && c.to == &to; });
  if (it == couplings_.end()) {
    throw NameError("'" + path() + "' has no coupling from '" + from.full_name() + "' to '" +
                    to.full_name() + "'");
  }
  if (sim_ != nullptr && sim_->in_step()) {
    Simulator::PendingOp op;
    op.kind = Simulator::PendingOp::Kind::kDecouple;
    op.where = this;
    op.from = &from;
    op.to = &to;
    sim_->defer(std::move(op));
  } else {
    apply_decouple(from, to);
  }
}

void Coupled::apply_decouple(PortBase& from, PortBase& to) {
  auto it = std::find_if(couplings_.begin(), couplings_.end(),
                         [&](const Coupling& c) { return c.from == &from && c.to == &to; });
  if (it == couplings_.end()) return;
  couplings_.erase(it);
  auto& links = from.links_;
  auto l = std::find(links.begin(), links.end(), &to);
  if (l != links.end()) links.erase(l);
  if (sim_ != nullptr) sim_->structure_changed();
}

void Coupled::select(const std::vector<std::string>& priority) {
  for (const std::string& n : priority) (void)component(n);  // every name must exist
  if (sim_ != nullptr && sim_->in_step()) {
    Simulator::PendingOp op;
    op.kind = Simulator::PendingOp::Kind::kSelect;
    op.where = this;
    op.priority = priority;
    sim_->defer(std::move(op));
  } else {
    apply_select(priority);
  }
}

void Coupled::apply_select(std::vector<std::string> priority) {
  auto rank = [&](const std::unique_ptr<Model>& m) {
    auto it = std::find(priority.begin(), priority.end(), m->name());
    return static_cast<std::size_t>(it - priority.begin());
  };
  std::stable_sort(components_.begin(), components_.end(),
                   [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  if (sim_ != nullptr) sim_->structure_changed();
}

}  // namespace scn::devs
