// Transition paths of one atomic model: internal, external, confluent, zero-time cascades,
// passive models, trace hook and counters, and the time-advance checks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scn/devs/devs.hpp"

using namespace scn::devs;

namespace {

// Records every call it gets, with the elapsed time where there is one.
class Recorder final : public Atomic {
 public:
  explicit Recorder(std::string name, Time period = kInfinity)
      : Atomic(std::move(name)), sigma_(period), period_(period) {}
  InPort<int> in{*this, "in"};
  OutPort<int> out{*this, "out"};
  std::vector<std::string> log;
  std::vector<int> received;

 private:
  void delta_int() override {
    log.push_back("int");
    sigma_ = period_;
  }
  void delta_ext(Time e) override {
    log.push_back("ext(" + std::to_string(e) + ")");
    for (int v : in.values()) received.push_back(v);
    sigma_ = std::isinf(period_) ? kInfinity : sigma_ - e;
  }
  void output() override {
    log.push_back("out");
    out.emit(static_cast<int>(log.size()));
  }
  Time ta() const override { return sigma_; }
  Time sigma_;
  Time period_;
};

// Emits `count` values, one per step, all at the same time (ta = 0), then goes passive.
class Burst final : public Atomic {
 public:
  Burst(std::string name, int count) : Atomic(std::move(name)), left_(count) {}
  OutPort<int> out{*this, "out"};

 private:
  void delta_int() override { --left_; }
  void delta_ext(Time) override {}
  void output() override { out.emit(left_); }
  Time ta() const override { return left_ > 0 ? 0.0 : kInfinity; }
  int left_;
};

class BadTa final : public Atomic {
 public:
  BadTa(std::string name, Time value) : Atomic(std::move(name)), value_(value) {}

 private:
  void delta_int() override {}
  void delta_ext(Time) override {}
  void output() override {}
  Time ta() const override { return value_; }
  Time value_;
};

}  // namespace

TEST(Atomic, InternalTransitionsAtEachPeriod) {
  auto root = std::make_unique<Coupled>("root");
  auto& r = root->emplace<Recorder>("r", 2.0);
  Simulator sim(std::move(root));
  EXPECT_EQ(sim.next_time(), 2.0);
  sim.run_until(7.0);
  EXPECT_EQ(r.counts().internal, 3u);  // t = 2, 4, 6
  EXPECT_EQ(r.counts().external, 0u);
  EXPECT_EQ(r.log, (std::vector<std::string>{"out", "int", "out", "int", "out", "int"}));
  EXPECT_DOUBLE_EQ(sim.time(), 7.0);
  EXPECT_DOUBLE_EQ(r.last_time(), 6.0);
  EXPECT_DOUBLE_EQ(r.next_time(), 8.0);
}

TEST(Atomic, ExternalTransitionGetsElapsedTimeAndValues) {
  auto root = std::make_unique<Coupled>("root");
  auto& in = root->add_in_port<int>("in");
  auto& r = root->emplace<Recorder>("r");
  root->couple(in, r.in);
  Simulator sim(std::move(root));
  sim.schedule_input(1.5, in, 7);
  sim.schedule_input(1.5, in, 8);
  sim.schedule_input(4.0, in, 9);
  sim.run();
  EXPECT_EQ(r.log, (std::vector<std::string>{"ext(1.500000)", "ext(2.500000)"}));
  EXPECT_EQ(r.received, (std::vector<int>{7, 8, 9}));
  EXPECT_EQ(sim.statistics().events, 3u);
}

TEST(Atomic, ConfluentDefaultIsInternalThenExternalWithZeroElapsed) {
  auto root = std::make_unique<Coupled>("root");
  auto& in = root->add_in_port<int>("in");
  auto& r = root->emplace<Recorder>("r", 1.0);
  root->couple(in, r.in);
  Simulator sim(std::move(root));
  sim.schedule_input(1.0, in, 5);  // same time as the internal event
  sim.run_until(1.0);
  EXPECT_EQ(r.counts().confluent, 1u);
  EXPECT_EQ(r.counts().internal, 0u);
  EXPECT_EQ(r.log, (std::vector<std::string>{"out", "int", "ext(0.000000)"}));
  EXPECT_EQ(r.received, (std::vector<int>{5}));
}

TEST(Atomic, ZeroTimeCascadeStaysAtOneTimeAndKeepsOrder) {
  auto root = std::make_unique<Coupled>("root");
  auto& b = root->emplace<Burst>("b", 4);
  auto& r = root->emplace<Recorder>("r");
  root->couple(b.out, r.in);
  Simulator sim(std::move(root));
  sim.run();
  EXPECT_EQ(sim.time(), 0.0);
  EXPECT_EQ(sim.statistics().steps, 4u);
  EXPECT_EQ(r.received, (std::vector<int>{4, 3, 2, 1}));
  EXPECT_EQ(r.counts().external, 4u);
  EXPECT_TRUE(is_passive(sim.next_time()));
}

TEST(Atomic, PassiveModelNeverTransitions) {
  auto root = std::make_unique<Coupled>("root");
  auto& r = root->emplace<Recorder>("r");
  Simulator sim(std::move(root));
  EXPECT_FALSE(sim.step());
  sim.run_until(100.0);
  EXPECT_EQ(r.counts().total(), 0u);
  EXPECT_EQ(sim.statistics().steps, 0u);
}

TEST(Atomic, TraceReportsOutputsAndTransitionKinds) {
  auto root = std::make_unique<Coupled>("root");
  auto& b = root->emplace<Burst>("b", 1);
  root->emplace<Recorder>("r");
  root->couple("b.out", "r.in");
  Simulator sim(std::move(root));
  std::vector<std::string> trace;
  sim.set_trace([&](const TraceRecord& rec) {
    std::string s = rec.model->name() + ":";
    switch (rec.kind) {
      case TraceRecord::Kind::kOutput: s += "out " + rec.port->name() + "=" + rec.port->describe(0); break;
      case TraceRecord::Kind::kInternal: s += "int"; break;
      case TraceRecord::Kind::kExternal: s += "ext"; break;
      case TraceRecord::Kind::kConfluent: s += "conf"; break;
    }
    trace.push_back(s);
  });
  sim.run();
  (void)b;
  EXPECT_EQ(trace, (std::vector<std::string>{"b:out out=1", "b:int", "r:ext"}));
  EXPECT_EQ(sim.statistics().transitions.internal, 1u);
  EXPECT_EQ(sim.statistics().transitions.external, 1u);
}

TEST(Atomic, NegativeOrNanTimeAdvanceIsRejectedWithTheModelNamed) {
  for (Time bad : {-1.0, std::nan("")}) {
    auto root = std::make_unique<Coupled>("root");
    root->emplace<BadTa>("broken", bad);
    try {
      Simulator sim(std::move(root));
      FAIL() << "expected TimeError";
    } catch (const TimeError& e) {
      EXPECT_NE(std::string(e.what()).find("'root.broken'"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("ta must be >= 0"), std::string::npos) << e.what();
    }
  }
}

TEST(Atomic, InputInThePastIsRejected) {
  auto root = std::make_unique<Coupled>("root");
  auto& in = root->add_in_port<int>("in");
  root->emplace<Recorder>("r", 1.0);
  Simulator sim(std::move(root));
  sim.run_until(3.0);
  EXPECT_THROW(sim.schedule_input(2.0, in, 1), TimeError);
}

TEST(Atomic, DuplicatePortNamesAreRejected) {
  class Twice final : public Atomic {
   public:
    Twice() : Atomic("twice") {}
    InPort<int> a{*this, "p"};
    InPort<double> b{*this, "p"};
    void delta_int() override {}
    void delta_ext(Time) override {}
    void output() override {}
    Time ta() const override { return kInfinity; }
  };
  EXPECT_THROW(Twice{}, NameError);
}
