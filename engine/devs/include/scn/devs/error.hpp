#pragma once
// Errors a user of the DEVS API can act on. Each message names the models and ports involved.

#include <stdexcept>
#include <string>

namespace scn::devs {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A coupling that cannot be made: wrong owner, wrong direction, mismatched value types.
class CouplingError final : public ModelError {
 public:
  using ModelError::ModelError;
};

/// A name given twice inside one coupled model, or a name that is not found.
class NameError final : public ModelError {
 public:
  using ModelError::ModelError;
};

/// A time advance that is negative or NaN, or an input scheduled in the past.
class TimeError final : public ModelError {
 public:
  using ModelError::ModelError;
};

}  // namespace scn::devs
