#pragma once
#include <cuda_runtime.h>

#include <string>

#include "solvo/error.hpp"

namespace solvo::cuda {

inline void check(cudaError_t status, const char* what) {
  if (status != cudaSuccess)
    throw Error(std::string("cuda backend: ") + what + ": " + cudaGetErrorString(status));
}

}  // namespace solvo::cuda
