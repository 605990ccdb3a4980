#pragma once
// A non-owning view of a column on the backend that owns it. Kernels take views by value;
// on CUDA the pointer is a device pointer, so host code never dereferences it directly.
#include <type_traits>

#include "solvo/config.hpp"

namespace solvo {

template <class T>
struct View {
  T* data = nullptr;
  Index size = 0;

  SOLVO_HD T& operator[](Index i) const { return data[i]; }
  /// A view of T converts to a view of const T.
  template <class U = T, class = std::enable_if_t<!std::is_const_v<U>>>
  SOLVO_HD operator View<const U>() const {
    return {data, size};
  }
};

}  // namespace solvo
