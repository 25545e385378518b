#pragma once
// Integrators behind one interface, chosen by name:
//   euler                explicit Euler, x += h f                               order 1
//   semi_implicit_euler  v += h q̈(q, v); q = q ⊕ h v (symplectic)              order 1
//   rk4                  classical Runge–Kutta                                  order 4
//   ab2, ab3, ab4        Adams–Bashforth, started (and restarted) with RK4      order k
//   hht                  HHT-α, α ∈ [−1/3, 0], γ = ½ − α, β = ¼(1 − α)²; equations of motion
//                        at t_{n+1}, Newmark updates with a_{n+1} = (1+α)q̈_{n+1} − αq̈_n
//                        (Arnold & Brüls 2007); Newton on M + (1+α)(γh ∂F/∂v + βh² ∂F/∂q)
//                        with the derivatives by finite differences, re-factored every step;
//                        numerical dissipation grows as α → −1/3          order 2
//   cvode_bdf, cvode_adams   SUNDIALS CVODE, adaptive, tolerances rtol/atol
//   arkode_erk, arkode_dirk  SUNDIALS ARKODE explicit RK / diagonally implicit RK
// Fixed-step methods take steps of `step` s (a final shorter step lands on the output time;
// Adams–Bashforth takes that one with RK4 and restarts). State events: the integrator stops at
// the first zero crossing of any g_i(t, x) in the allowed direction, located to `event_tol`
// (SUNDIALS root finding, or bracketing on a cubic Hermite interpolant for fixed-step methods
// followed by one exact step of the method onto the root).
#include <scn/solve/system.hpp>

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace scn::solve {

/// Thrown for a bad integrator name or parameter; the message lists the valid choices.
class IntegratorError final : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct IntegratorOptions {
  double step = 1e-3;        ///< fixed step h (s); initial/max step hint for adaptive methods
  double rtol = 1e-8;        ///< adaptive methods
  double atol = 1e-10;
  double max_step = 0.0;     ///< adaptive methods, 0 = unlimited
  double alpha = -0.05;      ///< HHT-α, in [−1/3, 0]
  double event_tol = 1e-10;  ///< event time tolerance (s), fixed-step methods
  double newton_tol = 1e-10; ///< HHT: relative correction tolerance
  int max_newton = 25;       ///< HHT
};

/// Builds options from name–value pairs ("step", "rtol", "atol", "max_step", "alpha",
/// "event_tol", "newton_tol", "max_newton"); unknown names and bad values throw.
IntegratorOptions parse_options(const std::map<std::string, double>& values);

enum class Direction { rising = 1, falling = -1, either = 0 };

/// A state event: fires when g(t, x) crosses zero in the given direction.
struct StateEvent {
  std::string name;
  std::function<double(double t, ConstVecRef x)> g;
  Direction direction = Direction::either;
};

struct AdvanceResult {
  double t = 0.0;
  int event = -1;            ///< index of the event that stopped the integration, −1 if none
  /// Every event located at t (the first is `event`): crossings that coincide within the
  /// location tolerance are reported together, none is lost.
  std::vector<int> events;
  bool event_fired() const { return event >= 0; }
};

/// Whether a method takes fixed steps of `step` or adapts its step to tolerances.
enum class Family { fixed_step, adaptive };

/// Called after every accepted step [t0, t1]; dense_output() is valid on that interval. The
/// same hook then hands the accepted state to DynamicSystem::accept_step.
using StepObserver = std::function<void(double t0, double t1)>;

struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;
  long restarts = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  const std::string& name() const { return name_; }
  /// Must be called before the first advance. (Re)starts at (t, x): clears multistep history, re-factors implicit methods.
  void reset(double t, ConstVecRef x);
  /// The system changed discontinuously at the current time (inputs, L0, element switched):
  /// restart multistep history, re-factor, recompute accelerations.
  void notify_discontinuity() { reset(t_, x_); }
  /// Replaces the event set (takes effect from the current time).
  void set_events(std::vector<StateEvent> events);
  /// Advances until t_out or the first event, whichever comes first.
  AdvanceResult advance(double t_out);
  /// Observes every accepted step (recording from dense output, extrema per step); the
  /// observer must not change the system. Empty: none.
  void set_step_observer(StepObserver observer) { observer_ = std::move(observer); }
  /// The state at t within the last accepted step [t0, t1] (cubic Hermite interpolant of the
  /// step for fixed-step methods, the method's own interpolant for SUNDIALS). Reading it
  /// never changes the trajectory. Throws IntegratorError outside the step.
  void dense_output(double t, VecRef x);
  virtual Family family() const = 0;

  double time() const { return t_; }
  const VecX& state() const { return x_; }
  const IntegratorStats& stats() const { return stats_; }
  const IntegratorOptions& options() const { return opt_; }

 protected:
  Integrator(std::string name, DynamicSystem& sys, const IntegratorOptions& opt);
  double eval_event(int i, double t, ConstVecRef x) const { return events_[i].g(t, x); }
  int num_events() const { return static_cast<int>(events_.size()); }
  const StateEvent& event(int i) const { return events_[i]; }
  /// Derived classes call this after each accepted step [t0, t1], with x_ the state at t1:
  /// first the observer (dense output over the step, the system's history still ending at
  /// t0), then the system's DynamicSystem::accept_step(t1, x_) (sampled histories).
  void step_accepted(double t0, double t1) {
    if (observer_) observer_(t0, t1);
    sys_.accept_step(t1, x_);
  }

  DynamicSystem& sys_;
  IntegratorOptions opt_;
  double t_ = 0.0;
  VecX x_;
  IntegratorStats stats_;

 private:
  virtual void do_reset() = 0;
  virtual void do_events_changed() {}
  virtual AdvanceResult do_advance(double t_out) = 0;
  virtual void do_dense_output(double t, VecRef x) = 0;
  std::string name_;
  StepObserver observer_;
  std::vector<StateEvent> events_;
  bool started_ = false;
};

/// Names accepted by make_integrator.
const std::vector<std::string>& integrator_names();
/// Builds an integrator by name; throws IntegratorError for an unknown name or bad option.
std::unique_ptr<Integrator> make_integrator(std::string_view name, DynamicSystem& sys,
                                            const IntegratorOptions& opt = {});

}  // namespace scn::solve
