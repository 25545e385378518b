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
  void init_roots();

  Kind kind_;
  SunContext ctx_;
  N_Vector y_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  void* mem_ = nullptr;
  std::vector<int> dirs_, found_;
};

}  // namespace scn::solve::detail
