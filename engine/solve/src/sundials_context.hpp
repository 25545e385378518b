#pragma once
// RAII owner of a SUNDIALS SUNContext (6.x signature: SUNContext_Create(nullptr, &ctx);
// 7.x takes an MPI communicator instead — only this class changes).
#include <sundials/sundials_context.h>

#include <stdexcept>

namespace scn::solve {

class SunContext final {
 public:
  SunContext() {
    if (SUNContext_Create(nullptr, &ctx_) != 0) throw std::runtime_error("SUNContext_Create failed");
  }
  ~SunContext() { SUNContext_Free(&ctx_); }
  SunContext(const SunContext&) = delete;
  SunContext& operator=(const SunContext&) = delete;
  operator SUNContext() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

}  // namespace scn::solve
