#pragma once
// SUNDIALS adapters (internal).
#include <scn/solve/integrator.hpp>
#include "sundials_context.hpp"

#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nvector.h>

#include <vector>

namespace scn::solve::detail {

class SundialsIntegrator final : public Integrator {
 public:
  enum class Kind { cvode_bdf, cvode_adams, arkode_erk, arkode_dirk };
  SundialsIntegrator(std::string name, Kind kind, DynamicSystem& sys, const IntegratorOptions& opt);
  ~SundialsIntegrator() override;

 private:
  static int rhs_fn(double t, N_Vector y, N_Vector ydot, void* user);
  static int root_fn(double t, N_Vector y, double* gout, void* user);
  void do_reset() override;
  void do_events_changed() override;
  AdvanceResult do_advance(double t_out) override;
  void do_dense_output(double t, VecRef x) override;
  Family family() const override { return Family::adaptive; }
  void init_roots();
  /// One internal step towards t_out (stop time set): the solver's flag.
  int one_step(double t_out, double& t);

  Kind kind_;
  SunContext ctx_;
  N_Vector y_ = nullptr, dky_ = nullptr;
  double t_step0_ = 0.0;  // start of the last accepted internal step
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  void* mem_ = nullptr;
  std::vector<int> dirs_, found_;
};

}  // namespace scn::solve::detail
