#pragma once
// solvo reports every user-facing failure as a solvo::Error with a message that names
// the offending thing (field, plugin, parameter, particle). Never a crash, never silence.
#include <stdexcept>
#include <string>

namespace solvo {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A backend was asked for that is not compiled into this build, or has no device here.
class BackendUnavailable : public Error {
 public:
  using Error::Error;
};

/// A simulation stopped because its state became invalid (NaN, collapsed time step, ...).
class DivergenceError : public Error {
 public:
  using Error::Error;
};

}  // namespace solvo
