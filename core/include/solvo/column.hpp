#pragma once
// Typed column handles: a column's name and element type declared once, so that the plugins
// that share a column name it by handle (solvo/columns.hpp, solvo/sph/columns.hpp) and a
// misspelt name or a wrong type is a compile error, not a run-time lookup failure.
namespace solvo {

template <class T>
struct Column {
  using value_type = T;
  const char* name;
};

}  // namespace solvo
