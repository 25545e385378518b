#include "scn/devs/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "internal.hpp"

namespace scn::devs {

// Indexed 4-ary min-heap of atomics ordered by (t_next, select order). Each atomic knows its
// slot, so a reschedule of an influencee is a sift in place: O(log n).
// Indexed 4-ary min-heap of atomics ordered by (t_next, select order). The slot of each
// atomic is kept in a dense array indexed by its select order, so a sift touches only the
// heap and that array, never the models, and a reschedule of an influencee is O(log n).
class Simulator::Scheduler {
 public:
  struct Entry {
    Time t;
    std::uint32_t index;
    Atomic* model;
  };

  [[nodiscard]] bool empty() const noexcept { return heap_.empty(); }
  [[nodiscard]] Time top_time() const noexcept { return heap_.empty() ? kInfinity : heap_[0].t; }

  // Forgets every entry without touching the models (some may be gone already).
  void reset(std::size_t n_models) {
    heap_.clear();
    slot_.assign(n_models, -1);
  }

  void set(Atomic& a, Time t) {
    std::int32_t& s = slot_[a.index_];
    if (s < 0) {
      s = static_cast<std::int32_t>(heap_.size());
      heap_.push_back(Entry{t, a.index_, &a});
      sift_up(heap_.size() - 1);
      return;
    }
    auto i = static_cast<std::size_t>(s);
    const bool earlier = t < heap_[i].t;
    heap_[i].t = t;
    if (earlier) {
      sift_up(i);
    } else {
      sift_down(i);
    }
  }

  void erase(const Atomic& a) noexcept {
    std::int32_t& s = slot_[a.index_];
    if (s < 0) return;
    auto i = static_cast<std::size_t>(s);
    s = -1;
    Entry last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    place(i, last);
    sift_up(i);
    sift_down(static_cast<std::size_t>(slot_[last.index]));
  }

  Atomic* pop() noexcept {
    Atomic* a = heap_[0].model;
    erase(*a);
    return a;
  }

 private:
  static bool less(const Entry& a, const Entry& b) noexcept {
    return a.t < b.t || (a.t == b.t && a.index < b.index);
  }
  void place(std::size_t i, const Entry& e) noexcept {
    heap_[i] = e;
    slot_[e.index] = static_cast<std::int32_t>(i);
  }
  void sift_up(std::size_t i) noexcept {
    const Entry e = heap_[i];
    while (i > 0) {
      const std::size_t p = (i - 1) / 4;
      if (!less(e, heap_[p])) break;
      place(i, heap_[p]);
      i = p;
    }
    place(i, e);
  }
  void sift_down(std::size_t i) noexcept {
    const Entry e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t c = 4 * i + 1;
      if (c >= n) break;
      std::size_t best = c;
      const std::size_t end = std::min(c + 4, n);
      for (std::size_t k = c + 1; k < end; ++k) {
        if (less(heap_[k], heap_[best])) best = k;
      }
      if (!less(heap_[best], e)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, e);
  }

  std::vector<Entry> heap_;
  std::vector<std::int32_t> slot_;  // by select order; -1 when not in the heap
};

Simulator::Simulator(std::unique_ptr<Coupled> root, Time start)
    : root_(std::move(root)), sched_(std::make_unique<Scheduler>()), t_now_(start) {
  if (!root_) throw ModelError("Simulator: the root model is null");
  if (!std::isfinite(start)) throw TimeError("Simulator: the start time must be finite");
  if (root_->parent() != nullptr) {
    throw ModelError("Simulator: the root '" + root_->path() + "' is a component of another model");
  }
  ensure_structure();
}

Simulator::~Simulator() {
  // Models may outlive nothing of ours, but keep their back-pointers from dangling.
  if (root_) detach(*root_);
}

void Simulator::detach(Model& m) noexcept {
  if (m.is_atomic()) {
    auto& a = static_cast<Atomic&>(m);
    a.attached_ = false;
    for (PortBase* p : a.ports_) {
      p->emitted_ = nullptr;
      p->atomic_ = nullptr;
    }
    return;
  }
  auto& c = static_cast<Coupled&>(m);
  c.sim_ = nullptr;
  for (const auto& child : c.components_) detach(*child);
}

void Simulator::structure_changed() noexcept {
  dirty_ = true;
  ++stats_.structure_changes;
}

void Simulator::defer(PendingOp op) { pending_.push_back(std::move(op)); }

void Simulator::retire(std::unique_ptr<Model> m) {
  detach(*m);
  if (in_step_) {
    retired_.push_back(std::move(m));
  }  // else: destroyed here; the next rebuild forgets every pointer to it
}

void Simulator::check_ta(const Atomic& a, Time ta) const {
  if (!(ta >= 0.0)) {
    std::ostringstream os;
    os << "time advance of '" << a.path() << "' is " << ta
       << " at t = " << t_now_ << ": ta must be >= 0 (return kInfinity for a passive state)";
    throw TimeError(os.str());
  }
}

// Depth first through the hierarchy in select order: that order is the priority order.
void Simulator::rebuild_order() {
  atoms_.clear();
  added_.clear();
  std::vector<Model*> stack{root_.get()};
  while (!stack.empty()) {
    Model* m = stack.back();
    stack.pop_back();
    if (m->is_atomic()) {
      auto* a = static_cast<Atomic*>(m);
      a->index_ = static_cast<std::uint32_t>(atoms_.size());
      atoms_.push_back(a);
      if (!a->attached_) added_.push_back(a);
      continue;
    }
    auto* c = static_cast<Coupled*>(m);
    c->sim_ = this;
    for (auto it = c->components_.rbegin(); it != c->components_.rend(); ++it) {
      stack.push_back(it->get());
    }
  }
  for (Atomic* a : added_) {
    for (PortBase* p : a->ports_) {
      p->atomic_ = a;
      if (!p->is_input()) p->emitted_ = &emitted_;
      p->reserve_bag(1);  // the first message of a step allocates nothing
    }
    a->t_last_ = t_now_;
    const Time ta = a->ta();
    check_ta(*a, ta);
    a->t_next_ = t_now_ + ta;
    a->attached_ = true;
  }
  added_.clear();
  // Everything due goes into the heap (models due at t_now_ included).
  sched_->reset(atoms_.size());
  now_.clear();
  for (Atomic* a : atoms_) {
    if (a->t_next_ != kInfinity) sched_->set(*a, a->t_next_);
  }
  ++epoch_;
  // Routing tables for every source of messages, so that no step pays for them.
  for (PortBase* p : root_->ports_) {
    if (p->is_input()) compute_routes(*p);
  }
  for (Atomic* a : atoms_) {
    for (PortBase* p : a->ports_) {
      if (!p->is_input()) compute_routes(*p);
    }
  }
}

void Simulator::ensure_structure() {
  if (!dirty_) return;
  dirty_ = false;
  rebuild_order();
}

std::size_t Simulator::atomic_count() {
  ensure_structure();
  return atoms_.size();
}

// The atomic input ports (and root output ports) reached from p through the couplings.
void Simulator::compute_routes(PortBase& p) {
  p.routes_.clear();
  route_stack_.assign(p.links_.rbegin(), p.links_.rend());
  while (!route_stack_.empty()) {
    PortBase* d = route_stack_.back();
    route_stack_.pop_back();
    Model& o = d->owner();
    if (o.is_atomic() || (&o == root_.get() && !d->is_input())) {
      p.routes_.push_back(d);
    } else {
      route_stack_.insert(route_stack_.end(), d->links_.rbegin(), d->links_.rend());
    }
  }
  p.routes_epoch_ = epoch_;
}

Time Simulator::next_time() {
  ensure_structure();
  Time t = sched_->top_time();
  if (!now_.empty()) t = std::min(t, t_now_);
  if (!inputs_.empty()) t = std::min(t, inputs_.front().time);
  return t;
}

Time Simulator::horizon() const noexcept {
  if (!pending_.empty() || !now_.empty()) return t_now_;
  Time t = sched_->top_time();
  if (!inputs_.empty()) t = std::min(t, inputs_.front().time);
  return t;
}

void Simulator::schedule_input_fn(Time t, PortBase& root_port, std::function<void()> push) {
  if (&root_port.owner() != root_.get() || !root_port.is_input()) {
    throw CouplingError("schedule_input: '" + root_port.full_name() +
                        "' is not an input port of the root model '" + root_->name() + "'");
  }
  if (!(t >= t_now_) || std::isinf(t)) {
    std::ostringstream os;
    os << "schedule_input on '" << root_port.full_name() << "' at t = " << t
       << ": the time must be finite and not before the current time " << t_now_;
    throw TimeError(os.str());
  }
  inputs_.push_back(ScheduledInput{t, input_seq_++, &root_port, std::move(push)});
  std::push_heap(inputs_.begin(), inputs_.end());
}

void Simulator::reschedule(Atomic& a, Time t) {
  a.t_last_ = t;  // before ta(): a model may compute its advance from last_time()
  const Time ta = a.ta();
  check_ta(a, ta);
  a.t_next_ = t + ta;
  if (a.t_next_ == t) {
    sched_->erase(a);
    now_.push_back(&a);
  } else if (a.t_next_ == kInfinity) {
    sched_->erase(a);
  } else {
    sched_->set(a, a.t_next_);
  }
}

bool Simulator::step() {
  if (in_step_) throw ModelError("Simulator::step called from inside a transition");
  const Time t = next_time();
  if (t == kInfinity) return false;

  in_step_ = true;
  struct StepGuard {  // leaves the simulator consistent if a model throws
    Simulator& s;
    ~StepGuard() {
      if (!s.in_step_) return;
      for (PortBase* p : s.emitted_) p->clear_bag();
      for (PortBase* p : s.filled_) p->clear_bag();
      s.emitted_.clear();
      s.filled_.clear();
      for (Atomic* a : s.imminent_) a->imminent_ = a->has_input_ = false;
      for (Atomic* a : s.influenced_) a->imminent_ = a->has_input_ = false;
      s.in_step_ = false;
      s.dirty_ = true;  // rebuild the schedule from the models' own times
    }
  } guard{*this};

  // Imminents, in select order.
  imminent_.clear();
  if (!now_.empty() && t == t_now_) imminent_.swap(now_);
  while (!sched_->empty() && sched_->top_time() == t) imminent_.push_back(sched_->pop());
  if (!std::is_sorted(imminent_.begin(), imminent_.end(),
                      [](const Atomic* a, const Atomic* b) { return a->index_ < b->index_; })) {
    std::sort(imminent_.begin(), imminent_.end(),
              [](const Atomic* a, const Atomic* b) { return a->index_ < b->index_; });
  }
  t_now_ = t;

  // Inputs from outside, then λ of every imminent.
  while (!inputs_.empty() && inputs_.front().time == t) {
    std::pop_heap(inputs_.begin(), inputs_.end());
    ScheduledInput in = std::move(inputs_.back());
    inputs_.pop_back();
    if (in.port->empty()) emitted_.push_back(in.port);
    in.push();
  }
  for (Atomic* a : imminent_) {
    a->imminent_ = true;
    const std::size_t before = emitted_.size();
    a->output();
    if (trace_) {
      for (std::size_t i = before; i < emitted_.size(); ++i) {
        trace_(TraceRecord{t, a, TraceRecord::Kind::kOutput, emitted_[i]});
      }
    }
  }

  // Route every bag along its flat table.
  for (PortBase* p : emitted_) {
    if (p->routes_epoch_ != epoch_) compute_routes(*p);
    p->deliver(filled_);
  }
  influenced_.clear();
  bool root_outputs = false;
  for (PortBase* f : filled_) {
    Atomic* a = f->atomic_;
    if (a == nullptr) {
      root_outputs = true;
      continue;
    }
    stats_.events += f->size();
    if (!a->has_input_) {
      a->has_input_ = true;
      if (!a->imminent_) influenced_.push_back(a);
    }
  }

  // Transitions in select order.
  auto by_index = [](const Atomic* a, const Atomic* b) { return a->index_ < b->index_; };
  const std::vector<Atomic*>* active = &imminent_;
  if (!influenced_.empty()) {
    if (!std::is_sorted(influenced_.begin(), influenced_.end(), by_index)) {
      std::sort(influenced_.begin(), influenced_.end(), by_index);
    }
    active_.clear();
    std::merge(imminent_.begin(), imminent_.end(), influenced_.begin(), influenced_.end(),
               std::back_inserter(active_), by_index);
    active = &active_;
  }
  for (Atomic* a : *active) {
    TraceRecord::Kind kind;
    if (a->imminent_ && a->has_input_) {
      a->delta_conf(t - a->t_last_);
      ++a->counts_.confluent;
      ++stats_.transitions.confluent;
      kind = TraceRecord::Kind::kConfluent;
    } else if (a->imminent_) {
      a->delta_int();
      ++a->counts_.internal;
      ++stats_.transitions.internal;
      kind = TraceRecord::Kind::kInternal;
    } else {
      a->delta_ext(t - a->t_last_);
      ++a->counts_.external;
      ++stats_.transitions.external;
      kind = TraceRecord::Kind::kExternal;
    }
    a->imminent_ = a->has_input_ = false;
    if (trace_) trace_(TraceRecord{t, a, kind, nullptr});
    reschedule(*a, t);
  }

  if (root_outputs && output_listener_) {
    for (PortBase* f : filled_) {
      if (f->atomic_ == nullptr) output_listener_(t, *f);
    }
  }
  for (PortBase* p : emitted_) p->clear_bag();
  for (PortBase* p : filled_) p->clear_bag();
  emitted_.clear();
  filled_.clear();
  ++stats_.steps;
  in_step_ = false;

  // Structure changes requested by the transitions take effect now.
  if (!pending_.empty()) {
    std::vector<PendingOp> ops;
    ops.swap(pending_);
    for (PendingOp& op : ops) {
      switch (op.kind) {
        case PendingOp::Kind::kAdd: op.where->apply_add(std::move(op.model)); break;
        case PendingOp::Kind::kRemove: op.where->apply_remove(op.target); break;
        case PendingOp::Kind::kCouple: op.where->apply_couple(*op.from, *op.to, op.coupling); break;
        case PendingOp::Kind::kDecouple: op.where->apply_decouple(*op.from, *op.to); break;
        case PendingOp::Kind::kSelect: op.where->apply_select(std::move(op.priority)); break;
      }
    }
  }
  // Models due at t again keep that time: rebuild_order puts them back in the heap.
  ensure_structure();
  retired_.clear();
  return true;
}

void Simulator::run_until(Time t_end) {
  while (next_time() <= t_end) step();
  if (std::isfinite(t_end) && t_end > t_now_) t_now_ = t_end;
}

void Simulator::run(std::uint64_t max_steps) {
  for (std::uint64_t i = 0; i < max_steps && step(); ++i) {
  }
}

}  // namespace scn::devs
