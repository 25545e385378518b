// Generator–processor–transducer (Zeigler et al. 2000, ch. 2): a generator emits a job every
// second, a processor takes 3 s per job and drops jobs that arrive while it is busy, and a
// transducer observes for 100 s. Every number below follows from those rules.
#include <gtest/gtest.h>

#include "scn/devs/devs.hpp"

using namespace scn::devs;

namespace {

class Generator final : public Atomic {
 public:
  Generator() : Atomic("generator") {}
  InPort<bool> stop{*this, "stop"};
  OutPort<int> job{*this, "job"};
  int emitted = 0;

 private:
  void delta_int() override { sigma_ = 1.0; }
  void delta_ext(Time e) override { sigma_ = stop.empty() ? sigma_ - e : kInfinity; }
  void delta_conf(Time) override { sigma_ = kInfinity; }  // stopped: ignore the due job
  void output() override { job.emit(++emitted); }
  Time ta() const override { return sigma_; }
  Time sigma_ = 1.0;
};

class Processor final : public Atomic {
 public:
  Processor() : Atomic("processor") {}
  InPort<int> job{*this, "job"};
  OutPort<int> done{*this, "done"};

 private:
  void delta_int() override {
    busy_ = false;
    sigma_ = kInfinity;
  }
  void delta_ext(Time e) override {
    if (busy_) {
      sigma_ -= e;  // drops the arriving job
      return;
    }
    current_ = job.values().front();
    busy_ = true;
    sigma_ = 3.0;
  }
  void output() override { done.emit(current_); }
  Time ta() const override { return sigma_; }
  bool busy_ = false;
  int current_ = 0;
  Time sigma_ = kInfinity;
};

class Transducer final : public Atomic {
 public:
  explicit Transducer(Time window) : Atomic("transducer"), sigma_(window), window_(window) {}
  InPort<int> arrived{*this, "arrived"};
  InPort<int> solved{*this, "solved"};
  OutPort<bool> stop{*this, "stop"};
  int n_arrived = 0;
  int n_solved = 0;
  [[nodiscard]] double throughput() const { return n_solved / window_; }

 private:
  void delta_int() override {
    observing_ = false;
    sigma_ = kInfinity;
  }
  void delta_ext(Time e) override {
    if (observing_) {
      n_arrived += static_cast<int>(arrived.size());
      n_solved += static_cast<int>(solved.size());
    }
    sigma_ -= e;
  }
  void output() override { stop.emit(true); }
  Time ta() const override { return sigma_; }
  Time sigma_;
  double window_;
  bool observing_ = true;
};

}  // namespace

TEST(GeneratorProcessorTransducer, ThroughputIsOneJobPerProcessingTime) {
  auto root = std::make_unique<Coupled>("gpt");
  auto& g = root->emplace<Generator>();
  auto& p = root->emplace<Processor>();
  auto& t = root->emplace<Transducer>(100.0);
  root->couple(g.job, p.job);
  root->couple(g.job, t.arrived);
  root->couple(p.done, t.solved);
  root->couple(t.stop, g.stop);
  Simulator sim(std::move(root));
  sim.run();

  // Jobs at t = 1..100 (the one at 100 is emitted in the same step as the stop). The
  // processor takes jobs 1, 4, 7, …: it is free again exactly when the next job arrives
  // (confluent: δint, then δext). Solved at 4, 7, …, 97 inside the window; the one at 100
  // comes with the end of the window, after δint closed it.
  EXPECT_EQ(g.emitted, 100);
  EXPECT_EQ(t.n_arrived, 99);
  EXPECT_EQ(t.n_solved, 32);
  EXPECT_NEAR(t.throughput(), 1.0 / 3.0, 0.02);
  EXPECT_EQ(p.counts().confluent, 33u);  // at 4, 7, …, 100
  EXPECT_EQ(p.counts().internal, 1u);    // job 100 done at 103, after the window
  EXPECT_DOUBLE_EQ(sim.time(), 103.0);
  EXPECT_TRUE(is_passive(sim.next_time()));
}
