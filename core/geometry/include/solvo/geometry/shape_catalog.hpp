#pragma once
// The shapes a scene or `solvo sample` can name, each with declared parameters (so the
// scene reference documents them and typos are errors like any other key). Every type
// also takes `translate`, `rotate` and `scale`; `union` and `difference` take their parts
// as a list under `of` (difference: the first minus the others).
#include <functional>
#include <string>
#include <vector>

#include "solvo/geometry/shape.hpp"
#include "solvo/parameters.hpp"

namespace solvo::geometry {

struct ShapeType {
  std::string name;
  std::string doc;
  Schema schema;             ///< the type's keys, transform keys included
  bool takes_parts = false;  ///< union, difference: parts under `of`
  /// Builds the shape (without its transform); `notes` receives fixes applied to meshes.
  std::function<ShapePtr(const Parameters&, std::vector<ShapePtr> parts,
                         std::vector<std::string>& notes)>
      make;
};

/// Every shape type, in documentation order.
const std::vector<ShapeType>& shape_types();
/// The type called `name`, or nullptr.
const ShapeType* find_shape_type(const std::string& name);
/// Builds a shape of `type` from checked parameters and its parts, and applies the
/// transform keys.
ShapePtr make_shape(const ShapeType& type, const Parameters& p, std::vector<ShapePtr> parts,
                    std::vector<std::string>& notes);

}  // namespace solvo::geometry
