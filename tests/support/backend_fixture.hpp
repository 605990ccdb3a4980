#pragma once
// The backend a test case runs on. CTest runs every backend-generic test executable once
// per backend (see tests/CMakeLists.txt), selecting it with SOLVO_TEST_BACKEND
// (openmp or cuda) and SOLVO_TEST_THREADS; reference() is always OpenMP with one thread,
// the oracle that other backends are compared with.
//
// Under [openmp1] backend() is configured like reference(), so a comparison of the two
// compares a result with itself and cannot fail: a test that compares with reference()
// skips that comparison when backend_is_reference() (saying so with WARN) and checks the
// physics, an analytic solution or an independently computed result on every backend.
#include "solvo/backend.hpp"

namespace solvo::test {

Backend& backend();
Backend& reference();
/// True when backend() computes exactly what reference() does (same description: OpenMP
/// with one thread), as under [openmp1] or [openmp] on a machine of one core.
bool backend_is_reference();

}  // namespace solvo::test
