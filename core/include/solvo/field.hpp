#pragma once
// Column types of the particle set. A column is named, typed, has an SI unit and an
// export flag: writers export every column whose flag is set, so a plugin's new field
// reaches ParaView without any writer change.
#include <cstdint>
#include <string>

#include "solvo/config.hpp"
#include "solvo/vec3.hpp"

namespace solvo {

enum class FieldType {
  scalar,   ///< Real (float, or double with SOLVO_DOUBLE)
  vec3,     ///< Vec3 of Real
  integer,  ///< std::int32_t
  real64,   ///< double, for sums that accumulate over many steps
};

const char* to_string(FieldType type);

template <class T>
struct FieldTypeOf;
template <>
struct FieldTypeOf<Real> {
  static constexpr FieldType value = FieldType::scalar;
};
template <>
struct FieldTypeOf<Vec3> {
  static constexpr FieldType value = FieldType::vec3;
};
template <>
struct FieldTypeOf<std::int32_t> {
  static constexpr FieldType value = FieldType::integer;
};
#if !defined(SOLVO_USE_DOUBLE)
template <>
struct FieldTypeOf<double> {
  static constexpr FieldType value = FieldType::real64;
};
#endif

std::size_t element_size(FieldType type);

struct FieldInfo {
  std::string name;
  FieldType type = FieldType::scalar;
  std::string unit;  ///< SI unit, e.g. "m/s"; "1" for dimensionless
  bool exported = true;
  std::string doc;
};

}  // namespace solvo
