#pragma once
// Combining operations for transform_reduce, usable on every backend.
#include "solvo/config.hpp"

namespace solvo {

struct Plus {
  template <class T>
  SOLVO_HD T operator()(T a, T b) const {
    return a + b;
  }
};
struct Min {
  template <class T>
  SOLVO_HD T operator()(T a, T b) const {
    return b < a ? b : a;
  }
};
struct Max {
  template <class T>
  SOLVO_HD T operator()(T a, T b) const {
    return a < b ? b : a;
  }
};

}  // namespace solvo
