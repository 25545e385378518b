// Coupled models: EIC/IC/EOC through a three-level hierarchy, select priority, typed-port
// checks and the errors a user can act on.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scn/devs/devs.hpp"

using namespace scn::devs;

namespace {

std::vector<std::string>* g_order = nullptr;  // transition order, for the select tests

// Passes every input on after `delay`, adding `add` to it.
class Relay final : public Atomic {
 public:
  Relay(std::string name, Time delay = 0.0, int add = 0)
      : Atomic(std::move(name)), delay_(delay), add_(add) {}
  InPort<int> in{*this, "in"};
  OutPort<int> out{*this, "out"};
  std::vector<int> seen;

 private:
  void delta_int() override {
    pending_.clear();
    sigma_ = kInfinity;
    if (g_order) g_order->push_back(name() + ":int");
  }
  void delta_ext(Time) override {
    for (int v : in.values()) {
      seen.push_back(v);
      pending_.push_back(v + add_);
    }
    sigma_ = delay_;
    if (g_order) g_order->push_back(name() + ":ext");
  }
  void output() override {
    for (int v : pending_) out.emit(v);
  }
  Time ta() const override { return sigma_; }
  Time delay_;
  int add_;
  Time sigma_ = kInfinity;
  std::vector<int> pending_;
};

class Source final : public Atomic {
 public:
  Source(std::string name, int value, Time at = 0.0) : Atomic(std::move(name)), value_(value), sigma_(at) {}
  OutPort<int> out{*this, "out"};
  OutPort<double> real{*this, "real"};

 private:
  void delta_int() override {
    sigma_ = kInfinity;
    if (g_order) g_order->push_back(name() + ":int");
  }
  void delta_ext(Time) override {}
  void output() override { out.emit(value_); }
  Time ta() const override { return sigma_; }
  int value_;
  Time sigma_;
};

// level(n) = coupled with input "in", output "out", holding a relay that adds n and, below
// it, level(n-1). in → relay → child → out, so a value passes every level twice.
std::unique_ptr<Coupled> level(int n) {
  auto c = std::make_unique<Coupled>("level" + std::to_string(n));
  auto& in = c->add_in_port<int>("in");
  auto& out = c->add_out_port<int>("out");
  auto& r = c->emplace<Relay>("relay", 1.0, n);
  c->couple(in, r.in);
  if (n == 1) {
    c->couple(r.out, out);
  } else {
    auto& child = c->add(level(n - 1));
    c->couple(r.out, static_cast<InPort<int>&>(child.port("in")));
    c->couple(static_cast<OutPort<int>&>(child.port("out")), out);
  }
  return c;
}

}  // namespace

TEST(Coupled, ThreeLevelHierarchyRoutesThroughEicIcEoc) {
  auto root = std::make_unique<Coupled>("root");
  auto& src = root->emplace<Source>("src", 100);
  auto& top = root->add(level(3));
  auto& sink = root->emplace<Relay>("sink");
  root->couple(src.out, static_cast<InPort<int>&>(top.port("in")));
  root->couple(static_cast<OutPort<int>&>(top.port("out")), sink.in);
  auto& result = root->add_out_port<int>("result");
  root->couple(sink.out, result);

  Simulator sim(std::move(root));
  std::vector<std::pair<Time, int>> results;
  sim.set_output_listener([&](Time t, const PortBase& p) {
    const auto& port = static_cast<const Port<int>&>(p);
    for (int v : port.values()) results.emplace_back(t, v);
  });
  sim.run();
  // Three relays of delay 1 s each add 3, 2, 1; the sink passes it on at once.
  ASSERT_EQ(sink.seen, (std::vector<int>{106}));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_DOUBLE_EQ(results[0].first, 3.0);
  EXPECT_EQ(results[0].second, 106);
  EXPECT_EQ(sim.atomic_count(), 5u);
}

TEST(Coupled, SelectOrdersSimultaneousTransitionsAndBagContents) {
  std::vector<std::string> order;
  g_order = &order;
  auto run = [&](const std::vector<std::string>& priority) {
    order.clear();
    auto root = std::make_unique<Coupled>("root");
    auto& a = root->emplace<Source>("a", 1);
    auto& b = root->emplace<Source>("b", 2);
    auto& c = root->emplace<Source>("c", 3);
    auto& sink = root->emplace<Relay>("sink");
    root->couple(a.out, sink.in);
    root->couple(b.out, sink.in);
    root->couple(c.out, sink.in);
    if (!priority.empty()) root->select(priority);
    Simulator sim(std::move(root));
    sim.run();
    return std::make_pair(order, sink.seen);
  };
  auto [order1, seen1] = run({});
  EXPECT_EQ(order1, (std::vector<std::string>{"a:int", "b:int", "c:int", "sink:ext", "sink:int"}));
  EXPECT_EQ(seen1, (std::vector<int>{1, 2, 3}));
  auto [order2, seen2] = run({"sink", "c", "a"});
  // sink first: its δext comes before the others' δint in the same step.
  EXPECT_EQ(order2, (std::vector<std::string>{"sink:ext", "c:int", "a:int", "b:int", "sink:int"}));
  EXPECT_EQ(seen2, (std::vector<int>{3, 1, 2}));
  // Same input, same order: run twice.
  EXPECT_EQ(run({"sink", "c", "a"}).first, order2);
  g_order = nullptr;
}

TEST(Coupled, MismatchedTypesAreRejectedWithBothPortsNamed) {
  auto root = std::make_unique<Coupled>("root");
  auto& src = root->emplace<Source>("src", 1);
  auto& r = root->emplace<Relay>("r");
  // The typed overload would not compile: root->couple(src.real, r.in);
  try {
    root->couple(static_cast<PortBase&>(src.real), static_cast<PortBase&>(r.in));
    FAIL() << "expected CouplingError";
  } catch (const CouplingError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'root.src.real'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'root.r.in'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("double"), std::string::npos) << msg;
    EXPECT_NE(msg.find("int"), std::string::npos) << msg;
  }
  EXPECT_THROW(root->couple("src.real", "r.in"), CouplingError);
}

TEST(Coupled, CouplingOutsideTheModelIsRejected) {
  auto root = std::make_unique<Coupled>("root");
  auto& inner = root->emplace<Coupled>("inner");
  auto& deep = inner.emplace<Relay>("deep");
  auto& r = root->emplace<Relay>("r");
  try {
    root->couple(r.out, deep.in);  // deep is a grandchild of root
    FAIL() << "expected CouplingError";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("'root.inner.deep' is neither 'root' nor one of its components"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(root->couple(r.in, r.in), CouplingError);    // starts at a component's input
  EXPECT_THROW(root->couple(r.out, r.out), CouplingError);  // ends at a component's output
  root->couple(r.out, r.in);                                 // feedback is allowed
  EXPECT_THROW(root->couple(r.out, r.in), CouplingError);    // but only once
}

TEST(Coupled, DuplicateAndUnknownNamesAreRejected) {
  auto root = std::make_unique<Coupled>("root");
  root->emplace<Relay>("x");
  try {
    root->emplace<Relay>("x");
    FAIL();
  } catch (const NameError& e) {
    EXPECT_NE(std::string(e.what()).find("already has a component named 'x'"), std::string::npos);
  }
  try {
    root->couple("x.out", "y.in");
    FAIL();
  } catch (const NameError& e) {
    EXPECT_NE(std::string(e.what()).find("no component 'y' (components: x)"), std::string::npos)
        << e.what();
  }
  try {
    root->couple("x.output", "x.in");
    FAIL();
  } catch (const NameError& e) {
    EXPECT_NE(std::string(e.what()).find("no port 'output' (ports: in, out)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(root->emplace<Relay>("a.b"), NameError);
  EXPECT_THROW(root->select({"nobody"}), NameError);
}
