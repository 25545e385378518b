// Adapters for SUNDIALS CVODE (BDF, Adams) and ARKODE (ERKStep, ARKStep implicit DIRK).
#include "sundials.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <sstream>

namespace scn::solve::detail {

namespace {
void check(int flag, const std::string& who, const char* call) {
  if (flag < 0) {
    std::ostringstream s;
    s << who << ": " << call << " failed with flag " << flag;
    throw std::runtime_error(s.str());
  }
}
}  // namespace

SundialsIntegrator::SundialsIntegrator(std::string name, Kind kind, DynamicSystem& sys,
                                       const IntegratorOptions& opt)
    : Integrator(std::move(name), sys, opt), kind_(kind) {
  y_ = N_VNew_Serial(sys.nx(), ctx_);
  dky_ = N_VNew_Serial(sys.nx(), ctx_);
  if (kind_ == Kind::cvode_bdf || kind_ == Kind::cvode_adams || kind_ == Kind::arkode_dirk) {
    A_ = SUNDenseMatrix(sys.nx(), sys.nx(), ctx_);
    LS_ = SUNLinSol_Dense(y_, A_, ctx_);
  }
}

SundialsIntegrator::~SundialsIntegrator() {
  if (mem_) {
    if (kind_ == Kind::cvode_bdf || kind_ == Kind::cvode_adams) CVodeFree(&mem_);
    else if (kind_ == Kind::arkode_erk) ERKStepFree(&mem_);
    else ARKStepFree(&mem_);
  }
  if (LS_) SUNLinSolFree(LS_);
  if (A_) SUNMatDestroy(A_);
  if (y_) N_VDestroy(y_);
  if (dky_) N_VDestroy(dky_);
}

int SundialsIntegrator::rhs_fn(double t, N_Vector y, N_Vector ydot, void* user) {
  auto* self = static_cast<SundialsIntegrator*>(user);
  const Eigen::Map<const VecX> x(N_VGetArrayPointer(y), self->sys_.nx());
  Eigen::Map<VecX> xd(N_VGetArrayPointer(ydot), self->sys_.nx());
  self->sys_.rhs(t, x, xd);
  ++self->stats_.rhs_evaluations;
  return 0;
}

int SundialsIntegrator::root_fn(double t, N_Vector y, double* gout, void* user) {
  auto* self = static_cast<SundialsIntegrator*>(user);
  const Eigen::Map<const VecX> x(N_VGetArrayPointer(y), self->sys_.nx());
  for (int i = 0; i < self->num_events(); ++i) gout[i] = self->eval_event(i, t, x);
  return 0;
}

void SundialsIntegrator::do_reset() {
  Eigen::Map<VecX>(N_VGetArrayPointer(y_), sys_.nx()) = x_;
  const std::string& who = name();
  if (!mem_) {
    switch (kind_) {
      case Kind::cvode_bdf:
      case Kind::cvode_adams:
        mem_ = CVodeCreate(kind_ == Kind::cvode_bdf ? CV_BDF : CV_ADAMS, ctx_);
        check(CVodeInit(mem_, rhs_fn, t_, y_), who, "CVodeInit");
        check(CVodeSetUserData(mem_, this), who, "CVodeSetUserData");
        check(CVodeSStolerances(mem_, opt_.rtol, opt_.atol), who, "CVodeSStolerances");
        check(CVodeSetLinearSolver(mem_, LS_, A_), who, "CVodeSetLinearSolver");
        check(CVodeSetMaxNumSteps(mem_, 1000000), who, "CVodeSetMaxNumSteps");
        if (opt_.max_step > 0) check(CVodeSetMaxStep(mem_, opt_.max_step), who, "CVodeSetMaxStep");
        break;
      case Kind::arkode_erk:
        mem_ = ERKStepCreate(rhs_fn, t_, y_, ctx_);
        check(ERKStepSetUserData(mem_, this), who, "ERKStepSetUserData");
        check(ERKStepSStolerances(mem_, opt_.rtol, opt_.atol), who, "ERKStepSStolerances");
        check(ERKStepSetMaxNumSteps(mem_, 1000000), who, "ERKStepSetMaxNumSteps");
        if (opt_.max_step > 0) check(ERKStepSetMaxStep(mem_, opt_.max_step), who, "ERKStepSetMaxStep");
        break;
      case Kind::arkode_dirk:
        mem_ = ARKStepCreate(nullptr, rhs_fn, t_, y_, ctx_);
        check(ARKStepSetUserData(mem_, this), who, "ARKStepSetUserData");
        check(ARKStepSStolerances(mem_, opt_.rtol, opt_.atol), who, "ARKStepSStolerances");
        check(ARKStepSetLinearSolver(mem_, LS_, A_), who, "ARKStepSetLinearSolver");
        check(ARKStepSetMaxNumSteps(mem_, 1000000), who, "ARKStepSetMaxNumSteps");
        if (opt_.max_step > 0) check(ARKStepSetMaxStep(mem_, opt_.max_step), who, "ARKStepSetMaxStep");
        break;
    }
    if (!mem_) throw std::runtime_error(who + ": could not create the SUNDIALS solver");
  } else {
    // Re-initialisation discards the history and the Jacobian: the restart after a discontinuity.
    switch (kind_) {
      case Kind::cvode_bdf:
      case Kind::cvode_adams: check(CVodeReInit(mem_, t_, y_), who, "CVodeReInit"); break;
      case Kind::arkode_erk: check(ERKStepReInit(mem_, rhs_fn, t_, y_), who, "ERKStepReInit"); break;
      case Kind::arkode_dirk: check(ARKStepReInit(mem_, nullptr, rhs_fn, t_, y_), who, "ARKStepReInit"); break;
    }
  }
  init_roots();
}

void SundialsIntegrator::do_events_changed() {
  if (mem_) init_roots();
}

void SundialsIntegrator::init_roots() {
  const int n = num_events();
  dirs_.resize(n);
  found_.resize(n);
  for (int i = 0; i < n; ++i) dirs_[i] = static_cast<int>(event(i).direction);
  const std::string& who = name();
  switch (kind_) {
    case Kind::cvode_bdf:
    case Kind::cvode_adams:
      check(CVodeRootInit(mem_, n, n ? root_fn : nullptr), who, "CVodeRootInit");
      if (n) check(CVodeSetRootDirection(mem_, dirs_.data()), who, "CVodeSetRootDirection");
      break;
    case Kind::arkode_erk:
      check(ERKStepRootInit(mem_, n, n ? root_fn : nullptr), who, "ERKStepRootInit");
      if (n) check(ERKStepSetRootDirection(mem_, dirs_.data()), who, "ERKStepSetRootDirection");
      break;
    case Kind::arkode_dirk:
      check(ARKStepRootInit(mem_, n, n ? root_fn : nullptr), who, "ARKStepRootInit");
      if (n) check(ARKStepSetRootDirection(mem_, dirs_.data()), who, "ARKStepSetRootDirection");
      break;
  }
}

int SundialsIntegrator::one_step(double t_out, double& t) {
  const std::string& who = name();
  int flag = 0;
  switch (kind_) {
    case Kind::cvode_bdf:
    case Kind::cvode_adams:
      check(CVodeSetStopTime(mem_, t_out), who, "CVodeSetStopTime");
      flag = CVode(mem_, t_out, y_, &t, CV_ONE_STEP);
      check(flag, who, "CVode");
      if (flag == CV_ROOT_RETURN) CVodeGetRootInfo(mem_, found_.data());
      break;
    case Kind::arkode_erk:
      check(ERKStepSetStopTime(mem_, t_out), who, "ERKStepSetStopTime");
      flag = ERKStepEvolve(mem_, t_out, y_, &t, ARK_ONE_STEP);
      check(flag, who, "ERKStepEvolve");
      if (flag == ARK_ROOT_RETURN) ERKStepGetRootInfo(mem_, found_.data());
      break;
    case Kind::arkode_dirk:
      check(ARKStepSetStopTime(mem_, t_out), who, "ARKStepSetStopTime");
      flag = ARKStepEvolve(mem_, t_out, y_, &t, ARK_ONE_STEP);
      check(flag, who, "ARKStepEvolve");
      if (flag == ARK_ROOT_RETURN) ARKStepGetRootInfo(mem_, found_.data());
      break;
  }
  return flag;
}

AdvanceResult SundialsIntegrator::do_advance(double t_out) {
  // One internal step at a time, so that every accepted step is observed with the solver's
  // own interpolant valid over it; the stop time makes the last step land on t_out. The
  // trajectory is the same as one call in normal mode with that stop time.
  for (;;) {
    double t = t_;
    const int flag = one_step(t_out, t);
    ++stats_.steps;
    t_step0_ = t_;
    t_ = t;
    x_ = Eigen::Map<const VecX>(N_VGetArrayPointer(y_), sys_.nx());
    sys_.project(x_);
    step_accepted(t_step0_, t_);
    const bool root = (flag == CV_ROOT_RETURN) || (flag == ARK_ROOT_RETURN);
    if (root) {
      AdvanceResult r{t_, -1, {}};
      for (int i = 0; i < num_events(); ++i)
        if (found_[i] != 0) r.events.push_back(i);
      if (!r.events.empty()) {
        r.event = r.events.front();
        return r;
      }
    }
    if (t_ >= t_out) return {t_, -1, {}};
  }
}

void SundialsIntegrator::do_dense_output(double t, VecRef x) {
  const std::string& who = name();
  if (t >= t_) {
    x = x_;
    return;
  }
  int flag = 0;
  switch (kind_) {
    case Kind::cvode_bdf:
    case Kind::cvode_adams: flag = CVodeGetDky(mem_, t, 0, dky_); break;
    case Kind::arkode_erk: flag = ERKStepGetDky(mem_, t, 0, dky_); break;
    case Kind::arkode_dirk: flag = ARKStepGetDky(mem_, t, 0, dky_); break;
  }
  if (flag < 0) {
    std::ostringstream s;
    s << who << ": dense output at t = " << t << " is outside the last step [" << t_step0_ << ", " << t_ << "]";
    throw IntegratorError(s.str());
  }
  x = Eigen::Map<const VecX>(N_VGetArrayPointer(dky_), sys_.nx());
  sys_.project(x);
}

}  // namespace scn::solve::detail
