// Dynamic structure: components and couplings added and removed while the simulation runs,
// between transitions.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scn/devs/devs.hpp"

using namespace scn::devs;

namespace {

// Counts what it receives; ticks every `period` when given one.
class Counter final : public Atomic {
 public:
  explicit Counter(std::string name, Time period = kInfinity, std::vector<std::string>* log = nullptr)
      : Atomic(std::move(name)), period_(period), log_(log) {}
  ~Counter() override {
    if (log_) log_->push_back(name() + " destroyed");
  }
  InPort<int> in{*this, "in"};
  OutPort<int> out{*this, "out"};
  int received = 0;
  Time first_seen = -1.0;

 private:
  void delta_int() override {}
  void delta_ext(Time e) override {
    received += static_cast<int>(in.size());
    if (first_seen < 0) first_seen = last_time() + e;
  }
  void output() override { out.emit(1); }
  Time ta() const override { return period_; }
  Time period_;
  std::vector<std::string>* log_;
};

// Every second adds a new Counter "c<k>" next to itself, fed by its own output — as the
// Scenario Generator allocates actors while the simulation runs.
class Spawner final : public Atomic {
 public:
  Spawner(int count, std::vector<std::string>* log) : Atomic("spawner"), left_(count), log_(log) {}
  OutPort<int> out{*this, "out"};
  int made = 0;

 private:
  void delta_int() override {
    auto& c = parent()->emplace<Counter>("c" + std::to_string(++made), kInfinity, log_);
    parent()->couple(out, c.in);
    --left_;
    // Not part of the model until the step ends.
    if (log_) log_->push_back("spawned " + c.name());
  }
  void delta_ext(Time) override {}
  void output() override { out.emit(made); }
  Time ta() const override { return left_ > 0 ? 1.0 : kInfinity; }
  int left_;
  std::vector<std::string>* log_;
};

// Removes a named sibling (or itself) at its first internal event.
class Remover final : public Atomic {
 public:
  Remover(std::string name, std::string victim, Time at)
      : Atomic(std::move(name)), victim_(std::move(victim)), sigma_(at) {}

 private:
  void delta_int() override {
    parent()->remove(victim_);
    sigma_ = kInfinity;
  }
  void delta_ext(Time) override {}
  void output() override {}
  Time ta() const override { return sigma_; }
  std::string victim_;
  Time sigma_;
};

}  // namespace

TEST(DynamicStructure, ComponentsAddedDuringTheRunStartAtTheirAddTime) {
  std::vector<std::string> log;
  auto root = std::make_unique<Coupled>("root");
  auto& s = root->emplace<Spawner>(3, &log);
  Simulator sim(std::move(root));
  sim.run();
  EXPECT_EQ(s.made, 3);
  auto& c1 = static_cast<Counter&>(sim.root().component("c1"));
  auto& c3 = static_cast<Counter&>(sim.root().component("c3"));
  // c1 is added at t = 1 (after the output of that step), so it hears the outputs at 2 and 3.
  EXPECT_EQ(c1.received, 2);
  EXPECT_DOUBLE_EQ(c1.first_seen, 2.0);
  EXPECT_EQ(c3.received, 0);
  EXPECT_DOUBLE_EQ(c3.last_time(), 3.0);
  EXPECT_EQ(sim.atomic_count(), 4u);
  EXPECT_GE(sim.statistics().structure_changes, 6u);  // three adds, three couplings
}

TEST(DynamicStructure, RemovedComponentStopsAndItsCouplingsGo) {
  std::vector<std::string> log;
  auto root = std::make_unique<Coupled>("root");
  auto& ticker = root->emplace<Counter>("ticker", 1.0);
  auto& a = root->emplace<Counter>("a", kInfinity, &log);
  auto& b = root->emplace<Counter>("b");
  root->couple(ticker.out, a.in);
  root->couple(ticker.out, b.in);
  root->emplace<Remover>("remover", "a", 2.5);
  Simulator sim(std::move(root));
  sim.run_until(5.0);
  EXPECT_EQ(log, (std::vector<std::string>{"a destroyed"}));
  EXPECT_EQ(b.received, 5);
  EXPECT_EQ(sim.root().find("a"), nullptr);
  EXPECT_EQ(sim.root().couplings().size(), 1u);
  EXPECT_EQ(sim.atomic_count(), 3u);
}

TEST(DynamicStructure, ModelMayRemoveItselfAndIsDestroyedAfterTheStep) {
  std::vector<std::string> log;
  auto root = std::make_unique<Coupled>("root");
  root->emplace<Remover>("self", "self", 1.0);
  auto& other = root->emplace<Counter>("other", 1.0);
  Simulator sim(std::move(root));
  sim.run_until(3.0);
  EXPECT_EQ(sim.root().find("self"), nullptr);
  EXPECT_EQ(other.counts().internal, 3u);
}

TEST(DynamicStructure, ChangesBetweenStepsApplyAtOnce) {
  auto root = std::make_unique<Coupled>("root");
  auto& ticker = root->emplace<Counter>("ticker", 1.0);
  Simulator sim(std::move(root));
  sim.run_until(2.0);
  auto& late = sim.root().emplace<Counter>("late");
  sim.root().couple(ticker.out, late.in);
  sim.run_until(4.0);
  EXPECT_EQ(late.received, 2);  // t = 3 and 4
  sim.root().decouple(ticker.out, late.in);
  sim.run_until(6.0);
  EXPECT_EQ(late.received, 2);
  EXPECT_THROW(sim.root().decouple(ticker.out, late.in), NameError);
  sim.root().remove("late");
  sim.run_until(7.0);
  EXPECT_EQ(sim.atomic_count(), 1u);
  EXPECT_EQ(ticker.counts().internal, 7u);
}
