#pragma once
// The backend a test case runs on. CTest runs every backend-generic test executable once
// per backend (see tests/CMakeLists.txt), selecting it with SOLVO_TEST_BACKEND
// (openmp or cuda) and SOLVO_TEST_THREADS; reference() is always OpenMP with one thread,
// the oracle that other backends are compared with.
#include "solvo/backend.hpp"

namespace solvo::test {

Backend& backend();
Backend& reference();

}  // namespace solvo::test
