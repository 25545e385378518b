#include "scn/devs/devstone.hpp"

#include <stdexcept>
#include <vector>

#include "scn/devs/model.hpp"

namespace scn::devs::devstone {

namespace {

// Starts passive; δext counts the messages and sets σ = 0; λ emits one message; δint sets
// σ = ∞. δconf is the Parallel DEVS default.
class Atom final : public Atomic {
 public:
  explicit Atom(std::string name) : Atomic(std::move(name)) {}
  InPort<int> in{*this, "in"};
  OutPort<int> out{*this, "out"};

 private:
  void delta_int() override { sigma_ = kInfinity; }
  void delta_ext(Time) override {
    messages_ += static_cast<int>(in.size());
    sigma_ = 0.0;
  }
  void output() override { out.emit(messages_); }
  Time ta() const override { return sigma_; }

  Time sigma_ = kInfinity;
  int messages_ = 0;
};

class Generator final : public Atomic {
 public:
  Generator() : Atomic("generator") {}
  OutPort<int> out{*this, "out"};

 private:
  void delta_int() override { sigma_ = kInfinity; }
  void delta_ext(Time) override {}
  void output() override { out.emit(0); }
  Time ta() const override { return sigma_; }
  Time sigma_ = 0.0;
};

class Level final : public Coupled {
 public:
  Level(Shape shape, int width, int depth);
  InPort<int>* in2 = nullptr;
  OutPort<int>* out2 = nullptr;
  InPort<int>& in = add_in_port<int>("in");
  OutPort<int>& out = add_out_port<int>("out");
};

Level::Level(Shape shape, int width, int depth) : Coupled("coupled" + std::to_string(depth)) {
  const bool two_inputs = shape == Shape::kHO || shape == Shape::kHOmod;
  if (two_inputs) in2 = &add_in_port<int>("in2");
  if (shape == Shape::kHO) out2 = &add_out_port<int>("out2");
  if (depth == 1) {
    auto& a = emplace<Atom>("inner_atomic");
    couple(in, a.in);
    couple(a.out, out);
    return;
  }
  auto& child = emplace<Level>(shape, width, depth - 1);
  couple(in, child.in);
  couple(child.out, out);
  const std::string suffix = "_" + std::to_string(depth);
  auto atom = [&](const std::string& n) -> Atom& { return emplace<Atom>(n + suffix); };

  if (shape != Shape::kHOmod) {
    if (shape == Shape::kHO) couple(*in2, *child.in2);
    Atom* prev = nullptr;
    for (int i = 1; i < width; ++i) {
      Atom& a = atom("atomic" + std::to_string(i));
      couple(shape == Shape::kHO ? *in2 : in, a.in);
      if (shape != Shape::kLI && prev != nullptr) couple(prev->out, a.in);
      if (shape == Shape::kHO) couple(a.out, *out2);
      prev = &a;
    }
    return;
  }

  // HOmod: layer 1 feeds the child's in2; layer 2 feeds all of layer 1; layers 3..w form a
  // triangle, atomic i feeding prev[i].
  std::vector<Atom*> prev;
  std::vector<Atom*> cur;
  for (int i = 1; i < width; ++i) {
    Atom& a = atom("atomic_1_" + std::to_string(i));
    couple(*in2, a.in);
    couple(a.out, *child.in2);
    prev.push_back(&a);
  }
  for (int i = 1; i < width; ++i) {
    Atom& a = atom("atomic_2_" + std::to_string(i));
    if (i == 1) couple(*in2, a.in);
    for (Atom* p : prev) couple(a.out, p->in);
    cur.push_back(&a);
  }
  prev.swap(cur);
  for (int layer = 3; layer <= width; ++layer) {
    cur.clear();
    for (std::size_t i = 1; i < prev.size(); ++i) {
      Atom& a = atom("atomic_" + std::to_string(layer) + "_" + std::to_string(i));
      if (i == 1) couple(*in2, a.in);
      couple(a.out, prev[i]->in);
      cur.push_back(&a);
    }
    prev.swap(cur);
  }
}

}  // namespace

Shape parse_shape(std::string_view name) {
  if (name == "LI") return Shape::kLI;
  if (name == "HI") return Shape::kHI;
  if (name == "HO") return Shape::kHO;
  if (name == "HOmod") return Shape::kHOmod;
  throw std::invalid_argument("unknown DEVStone model '" + std::string(name) +
                              "' (expected LI, HI, HO or HOmod)");
}

std::string_view shape_name(Shape s) {
  switch (s) {
    case Shape::kLI: return "LI";
    case Shape::kHI: return "HI";
    case Shape::kHO: return "HO";
    case Shape::kHOmod: return "HOmod";
  }
  return "?";
}

std::unique_ptr<Coupled> make(Shape shape, int width, int depth) {
  if (width < 1 || depth < 1) {
    throw std::invalid_argument("DEVStone width and depth must be >= 1 (got " +
                                std::to_string(width) + " x " + std::to_string(depth) + ")");
  }
  auto root = std::make_unique<Coupled>("devstone");
  auto& top = root->emplace<Level>(shape, width, depth);
  auto& gen = root->emplace<Generator>();
  root->couple(gen.out, top.in);
  if (top.in2 != nullptr) root->couple(gen.out, *top.in2);
  return root;
}

Expected expected(Shape shape, int width, int depth) {
  const std::uint64_t w = static_cast<std::uint64_t>(width);
  const std::uint64_t d = static_cast<std::uint64_t>(depth);
  Expected e{};
  switch (shape) {
    case Shape::kLI:
      e.atomics = (w - 1) * (d - 1) + 1;
      e.internal_transitions = e.atomics;
      e.events = e.atomics;
      break;
    case Shape::kHI:
    case Shape::kHO:
      e.atomics = (w - 1) * (d - 1) + 1;
      e.internal_transitions = (w - 1) * w / 2 * (d - 1) + 1;
      e.events = e.internal_transitions;
      break;
    case Shape::kHOmod: {
      e.atomics = ((w - 1) + (w - 1) * w / 2) * (d - 1) + 1;
      std::uint64_t sum = 0;
      for (std::uint64_t k = 1; k + 1 <= d; ++k) {
        sum += (1 + (k - 1) * (w - 1)) * (w - 1) * w / 2 + (w - 1) * (w + (k - 1) * (w - 1));
      }
      e.internal_transitions = 1 + sum;
      std::uint64_t aux = 0;
      for (std::uint64_t i = 2; i + 1 <= d; ++i) aux += 1 + (i - 1) * (w - 1);
      e.events = 1 + 2 * (w - 1) + aux * 2 * (w - 1) * (w - 1) +
                 (aux + 1) * ((w - 1) * (w - 1) + (w - 2) * (w - 1) / 2);
      break;
    }
  }
  e.external_transitions = e.internal_transitions;
  return e;
}

}  // namespace scn::devs::devstone
